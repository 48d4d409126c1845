# double_pendulum: simulates a double pendulum and prints its energy over time
# (what scripts/demo.sh runs).
add_executable(double_pendulum main.cpp)
target_link_libraries(double_pendulum PRIVATE Sinew::engine)
sinew_warnings(double_pendulum)
