// Simbody side of the Integrate benchmarks (IntegratorPeer.h): compiles the
// SimbodyIntegrationPeer members (tests/oracle/simbody/SimbodyIntegrationPeerImpl.h)
// into sinew_bench, C++17 and without NDEBUG (bench/simbody/CMakeLists.txt).
#include "bench/simbody/IntegratorPeer.h"
#include "tests/oracle/simbody/SimbodyIntegrationPeerImpl.h"
