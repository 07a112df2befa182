#pragma once
// Measures this CPU's peak float FMA rate and its read bandwidth for a
// buffer of a given size (the engine's weight working set), for the
// roofline bound of bench_nn: t >= max(FMAs / FMA rate, bytes / bandwidth).

#include <cstddef>

namespace syncarm::bench {

/// Float FMAs per second, 8-wide vectors, 12 independent chains (enough to
/// hide the FMA latency on current x86 cores), one thread.
double measureFmaRate();

/// Bytes per second reading `bytes` sequentially, repeatedly (so the buffer
/// is cache-resident if it fits), 8 vector accumulators, one thread.
double measureReadBandwidth(std::size_t bytes);

}  // namespace syncarm::bench
