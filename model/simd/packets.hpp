// A loop over n items in packets of kLanes, for the kernels that keep kLanes partial sums (the
// fast path's passes over modes): body(i, lane) for every item i, lane = i mod kLanes, the full
// packets first at a constant width, then the rest.
//
//   double s[kLanes] = {};
//   simd::for_each_in_packets<kLanes>(n, [&](int i, int lane) RAILVV_ALWAYS_INLINE { s[lane] += x[i] * y[i]; });
//
// Why: written as one loop over packets of variable width (min(kLanes, n - i0)), GCC 12
// vectorised the packets worse (FastRail's pass 5-10 % slower, the wheel's surface sums twice as
// slow, in microbenchmarks). The body must be inlined (RAILVV_ALWAYS_INLINE) to be compiled for the
// caller's target clone (AVX-512, AVX2, baseline). Not every kernel gains: the weighted dot
// products of the wheel's step compliance (WheelCompliance) are twice as slow this way and keep
// their loop.
#pragma once

#define RAILVV_ALWAYS_INLINE __attribute__((always_inline))
// The target clones of a kernel template. Clang (14) does not multiversion templates, so its
// builds (the sanitized one, build-sanitize/) compile such a kernel for the baseline only.
#if defined(__clang__)
#define RAILVV_TEMPLATE_TARGET_CLONES
#else
#define RAILVV_TEMPLATE_TARGET_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif

namespace railvv::simd {

template <int kLanes, class Body>
RAILVV_ALWAYS_INLINE inline void for_each_in_packets(int n, Body&& body) {
  int i0 = 0;
  for (; i0 + kLanes <= n; i0 += kLanes) {
    for (int lane = 0; lane < kLanes; ++lane) body(i0 + lane, lane);
  }
  for (int lane = 0; i0 + lane < n; ++lane) body(i0 + lane, lane);
}

}  // namespace railvv::simd
