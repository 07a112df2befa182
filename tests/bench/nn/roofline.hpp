#pragma once
// Measures this CPU's peak float multiply-add rate and its read bandwidth
// for a buffer of a given size (the engine's weight working set), for the
// roofline bound of bench_nn: t >= max(mul-adds / rate, bytes / bandwidth).
// ("FMA" in the names: one multiply and one add, unfused, as the engine's
// bit-exact kernel computes them.)

#include <cstddef>

namespace syncarm::bench {

/// Float multiply-adds (a rounded multiply, then a rounded add) per second
/// with the widest vectors the engine's run-time clone uses on this CPU (16
/// lanes with AVX-512, 8 with AVX2, else 4), 12 independent chains (enough to
/// hide the latency on current x86 cores), one thread, best of 400 short trials.
double measureFmaRate();

/// Bytes per second reading `bytes` sequentially, repeatedly (so the buffer
/// is cache-resident if it fits), 8 vector accumulators, one thread, best of
/// 400 trials of 4 passes.
double measureReadBandwidth(std::size_t bytes);

/// One sequential pass over p[0, n) (n a multiple of 128 floats, p 64-byte
/// aligned) with the widest vectors and 8 accumulators, as in
/// measureReadBandwidth; returns a sum so that the reads stay. bench_nn's
/// StreamRead times it per call over the engine's weights, like FlightEngine.
float readOnce(const float* p, std::size_t n);

}  // namespace syncarm::bench
