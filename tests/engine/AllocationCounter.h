#pragma once
// Counts heap allocations made by the calling thread between start and stop
// (the test binary replaces the global operator new).
namespace sinew::testing {
void startCountingAllocations();
/// Returns the number of allocations since start.
long stopCountingAllocations();
}  // namespace sinew::testing
