# A stand-alone project that uses an installed Sinew exactly as an embedding
# project would. Built by the consumer_find_package test (RunConsumerTest.cmake).
cmake_minimum_required(VERSION 3.21)
project(SinewConsumer LANGUAGES CXX)

find_package(Sinew 0.1 REQUIRED)
message(STATUS "SinewConsumer: using Sinew ${Sinew_VERSION} from ${Sinew_DIR}")

add_executable(sinew_consumer main.cpp)
# Sinew::engine brings its include path, Eigen and C++20 along.
target_link_libraries(sinew_consumer PRIVATE Sinew::engine)
