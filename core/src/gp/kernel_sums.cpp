#include "kernel_sums.hpp"

#include <immintrin.h>

#include <cmath>

namespace sceam::detail {
namespace {

// e^x for x <= 0 in single precision (Cephes' expf: x = n ln2 + r, a degree-6
// polynomial for e^r, then 2^n by exponent arithmetic); relative error below 1.2e-7.
// Eigen's generic pexp takes twice as long, and exp is most of the kernel's cost.
inline __m256 ExpOfNonPositive(__m256 x) {
  x = _mm256_min_ps(_mm256_max_ps(x, _mm256_set1_ps(-87.0f)), _mm256_setzero_ps());
  const __m256 n = _mm256_round_ps(_mm256_mul_ps(x, _mm256_set1_ps(1.44269504088896341f)),
                                   _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m256 r = _mm256_fnmadd_ps(n, _mm256_set1_ps(0.693359375f), x);
  r = _mm256_fnmadd_ps(n, _mm256_set1_ps(-2.12194440e-4f), r);
  __m256 p = _mm256_set1_ps(1.9875691500e-4f);
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.3981999507e-3f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(8.3334519073e-3f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(4.1665795894e-2f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(1.6666665459e-1f));
  p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(5.0000001201e-1f));
  p = _mm256_fmadd_ps(p, _mm256_mul_ps(r, r), _mm256_add_ps(r, _mm256_set1_ps(1.0f)));
  const __m256i exponent =
      _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(n), _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(p, _mm256_castsi256_ps(exponent));
}

template <KernelType kKernel>
inline __m256 Kernel(__m256 squared_distance, __m256 scale) {
  if constexpr (kKernel == KernelType::kMatern52) {
    // k = (1 + s + s²/3) e^{−s}, s = √5 r / l
    const __m256 s = _mm256_mul_ps(_mm256_sqrt_ps(squared_distance), scale);
    const __m256 polynomial = _mm256_add_ps(
        _mm256_add_ps(_mm256_set1_ps(1.0f), s),
        _mm256_mul_ps(_mm256_mul_ps(s, s), _mm256_set1_ps(1.0f / 3.0f)));
    return _mm256_mul_ps(polynomial, ExpOfNonPositive(_mm256_sub_ps(_mm256_setzero_ps(), s)));
  } else {
    // k = e^{−r² / 2l²}; scale = −1 / 2l²
    return ExpOfNonPositive(_mm256_mul_ps(squared_distance, scale));
  }
}

template <KernelType kKernel>
void Sums(const GpOptions& options, const WeightedPoints& points, const float* cell_x, int count,
          float cell_y, double* sums) {
  const float inverse_length = static_cast<float>(1.0 / options.length_scale_m);
  const __m256 scale = _mm256_set1_ps(kKernel == KernelType::kMatern52
                                          ? std::sqrt(5.0f) * inverse_length
                                          : -0.5f * inverse_length * inverse_length);
  const std::size_t n = points.x.size();
  int j = 0;
  for (; j + 8 <= count; j += 8) {
    const __m256 x = _mm256_loadu_ps(cell_x + j);
    __m256d low = _mm256_setzero_pd();
    __m256d high = _mm256_setzero_pd();
    for (std::size_t i = 0; i < n; ++i) {
      const __m256 dx = _mm256_sub_ps(x, _mm256_set1_ps(points.x[i]));
      const float dy = cell_y - points.y[i];
      const __m256 squared = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_set1_ps(dy * dy));
      const __m256 k = Kernel<kKernel>(squared, scale);
      const __m256d weight = _mm256_set1_pd(points.weight[i]);
      low = _mm256_fmadd_pd(weight, _mm256_cvtps_pd(_mm256_castps256_ps128(k)), low);
      high = _mm256_fmadd_pd(weight, _mm256_cvtps_pd(_mm256_extractf128_ps(k, 1)), high);
    }
    _mm256_storeu_pd(sums + j, low);
    _mm256_storeu_pd(sums + j + 4, high);
  }
  if (j < count) {  // the last partial block, padded
    float padded[8] = {};
    for (int k = j; k < count; ++k) padded[k - j] = cell_x[k];
    double block[8];
    Sums<kKernel>(options, points, padded, 8, cell_y, block);
    for (int k = j; k < count; ++k) sums[k] = block[k - j];
  }
}

}  // namespace

void KernelSumsAlongRow(const GpOptions& options, const WeightedPoints& points,
                        const float* cell_x, int count, float cell_y, double* sums) {
  if (options.kernel == KernelType::kMatern52) {
    Sums<KernelType::kMatern52>(options, points, cell_x, count, cell_y, sums);
  } else {
    Sums<KernelType::kRbf>(options, points, cell_x, count, cell_y, sums);
  }
}

}  // namespace sceam::detail
