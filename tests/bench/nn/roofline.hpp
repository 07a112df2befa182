#pragma once
// Measures this CPU's peak float FMA rate and its read bandwidth for a
// buffer of a given size (the engine's weight working set), for the
// roofline bound of bench_nn: t >= max(FMAs / FMA rate, bytes / bandwidth).

#include <cstddef>

namespace syncarm::bench {

/// Float FMAs per second with the engine's widest vectors (16 lanes with
/// AVX-512, else 8), 12 independent chains (enough to hide the FMA latency
/// on current x86 cores), one thread, best of 400 short trials.
double measureFmaRate();

/// Bytes per second reading `bytes` sequentially, repeatedly (so the buffer
/// is cache-resident if it fits), 8 vector accumulators, one thread, best of
/// 400 trials of 4 passes.
double measureReadBandwidth(std::size_t bytes);

}  // namespace syncarm::bench
