#include "core/solve/rewards.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <mutex>

#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/util/parallel.h"

namespace styleirl {

Status validate_weights(const Mdp& mdp, std::span<const double> w) {
  if (static_cast<int>(w.size()) != mdp.num_features()) {
    return Error{"expected " + std::to_string(mdp.num_features()) +
                 " weights (one per feature), got " + std::to_string(w.size())};
  }
  for (size_t k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k])) {
      return Error{"weight " + std::to_string(k) + " is not a finite number"};
    }
  }
  return {};
}

namespace {

// K known at compile time lets the compiler unroll the dot product; kDynamic handles the rest.
constexpr int kDynamic = 0;

// w . Phi for one edge, in double: even features summed in one lane, odd ones in the other,
// then the two lanes added (the same order for every edge and every K, so equal feature
// vectors give equal rewards). With SSE2 (every x86-64) two features are converted and
// multiplied at once: the scalar loop's single chain of dependent additions made the reward
// pass cost three times its memory traffic.
template <int K>
inline double dot(const float* p, const double* w, int k_runtime) {
  const int k = K == kDynamic ? k_runtime : K;
#if defined(__SSE2__)
  __m128d acc = _mm_setzero_pd();
  int f = 0;
  for (; f + 2 <= k; f += 2) {
    double two_floats;  // memcpy: p + f need not be 8-byte aligned
    std::memcpy(&two_floats, p + f, sizeof two_floats);
    const __m128 pair = _mm_castpd_ps(_mm_set_sd(two_floats));
    acc = _mm_add_pd(acc, _mm_mul_pd(_mm_cvtps_pd(pair), _mm_loadu_pd(w + f)));
  }
  double sum = _mm_cvtsd_f64(_mm_add_sd(acc, _mm_unpackhi_pd(acc, acc)));
  if (f < k) sum += w[f] * static_cast<double>(p[f]);
  return sum;
#else
  double even = 0.0, odd = 0.0;
  int f = 0;
  for (; f + 2 <= k; f += 2) {
    even += w[f] * static_cast<double>(p[f]);
    odd += w[f + 1] * static_cast<double>(p[f + 1]);
  }
  double sum = even + odd;
  if (f < k) sum += w[f] * static_cast<double>(p[f]);
  return sum;
#endif
}

template <int K>
double rewards_range(const float* phi, const double* w, int k_runtime, int64_t begin, int64_t end,
                     double* out) {
  const int k = K == kDynamic ? k_runtime : K;
  double max_abs = 0.0;
  for (int64_t e = begin; e < end; ++e) {
    const double sum = dot<K>(phi + e * k, w, k_runtime);
    out[e - begin] = sum;
    max_abs = std::max(max_abs, std::abs(sum));
  }
  return max_abs;
}

#if defined(__x86_64__)
// The same sums with AVX2: the products of four features at once, then the pairs (even, odd)
// added in order, as dot() adds them (starting from zero, so a product of -0 sums to +0 there
// too). No FMA: a fused multiply-add would round differently. About three times fewer
// instructions an edge than dot(), which made the reward pass compute-bound.
template <int K>
__attribute__((target("avx2"))) double rewards_range_avx2(const float* phi, const double* w,
                                                          int k_runtime, int64_t begin, int64_t end,
                                                          double* out) {
  const int k = K == kDynamic ? k_runtime : K;
  const int quads = k / 4, pairs = k / 2;
  double max_abs = 0.0;
  for (int64_t e = begin; e < end; ++e) {
    const float* p = phi + e * k;
    __m128d acc = _mm_setzero_pd();
    for (int q = 0; q < quads; ++q) {
      const __m256d products =
          _mm256_mul_pd(_mm256_cvtps_pd(_mm_loadu_ps(p + 4 * q)), _mm256_loadu_pd(w + 4 * q));
      acc = _mm_add_pd(acc, _mm256_castpd256_pd128(products));
      acc = _mm_add_pd(acc, _mm256_extractf128_pd(products, 1));
    }
    if (2 * quads < pairs) {  // one pair left over
      double two_floats;
      std::memcpy(&two_floats, p + 4 * quads, sizeof two_floats);
      const __m128 pair = _mm_castpd_ps(_mm_set_sd(two_floats));
      acc = _mm_add_pd(acc, _mm_mul_pd(_mm_cvtps_pd(pair), _mm_loadu_pd(w + 4 * quads)));
    }
    double sum = _mm_cvtsd_f64(_mm_add_sd(acc, _mm_unpackhi_pd(acc, acc)));
    if (2 * pairs < k) sum += w[2 * pairs] * static_cast<double>(p[2 * pairs]);
    out[e - begin] = sum;
    max_abs = std::max(max_abs, std::abs(sum));
  }
  return max_abs;
}
#endif

using RangeFn = RewardRange::Fn;

template <template <int> class Kernel>
RangeFn pick_k(int k) {
  switch (k) {
    case 1:
      return Kernel<1>::fn;
    case 2:
      return Kernel<2>::fn;
    case 3:
      return Kernel<3>::fn;
    case 4:
      return Kernel<4>::fn;
    case 5:
      return Kernel<5>::fn;
    case 6:
      return Kernel<6>::fn;
    case 7:
      return Kernel<7>::fn;
    case 8:
      return Kernel<8>::fn;
    case 12:
      return Kernel<12>::fn;
    case 16:
      return Kernel<16>::fn;
    default:
      return Kernel<kDynamic>::fn;
  }
}

template <int K>
struct Portable {
  static constexpr RangeFn fn = rewards_range<K>;
};
#if defined(__x86_64__)
template <int K>
struct Avx2 {
  static constexpr RangeFn fn = rewards_range_avx2<K>;
};
#endif

RangeFn pick(int k, RewardKernel kernel) {
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (kernel == RewardKernel::kAuto && avx2) return pick_k<Avx2>(k);
#else
  (void)kernel;
#endif
  return pick_k<Portable>(k);
}

}  // namespace

RewardRange::RewardRange(const Mdp& mdp, std::span<const double> w, RewardKernel kernel)
    : fn_(pick(mdp.num_features(), kernel)),
      phi_(mdp.features().data()),
      w_(w.data()),
      k_(mdp.num_features()) {
  assert(static_cast<int>(w.size()) == mdp.num_features());
}

double compute_rewards(const Mdp& mdp, std::span<const double> w, std::span<double> out,
                       RewardKernel kernel) {
  assert(static_cast<int64_t>(out.size()) == mdp.num_edges());
  const RewardRange rewards(mdp, w, kernel);
  std::mutex mutex;
  double max_abs = 0.0;
  parallel_for(0, mdp.num_edges(), [&](int64_t b, int64_t e) {
    const double m = rewards(b, e, out.data());
    std::lock_guard lock(mutex);
    max_abs = std::max(max_abs, m);
  });
  return max_abs;
}

}  // namespace styleirl
