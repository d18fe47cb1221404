#include "kernel_sums.hpp"

#include <immintrin.h>

#include "simd_exp.hpp"

#include <cmath>

namespace sceam::detail {
namespace {

template <KernelType kKernel>
inline __m256 Kernel(__m256 squared_distance, __m256 scale) {
  if constexpr (kKernel == KernelType::kMatern52) {
    // k = (1 + s + s²/3) e^{−s}, s = √5 r / l
    const __m256 s = _mm256_mul_ps(_mm256_sqrt_ps(squared_distance), scale);
    const __m256 polynomial =
        _mm256_add_ps(_mm256_add_ps(_mm256_set1_ps(1.0f), s),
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
  const __m256 scale =
      _mm256_set1_ps(kKernel == KernelType::kMatern52 ? std::sqrt(5.0f) * inverse_length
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

template <KernelType kKernel>
inline __m256d KernelDouble(__m256d squared_distance, __m256d scale) {
  if constexpr (kKernel == KernelType::kMatern52) {
    const __m256d s = _mm256_mul_pd(_mm256_sqrt_pd(squared_distance), scale);
    const __m256d polynomial =
        _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(1.0), s),
                      _mm256_mul_pd(_mm256_mul_pd(s, s), _mm256_set1_pd(1.0 / 3.0)));
    return _mm256_mul_pd(polynomial, ExpOfNonPositive(_mm256_sub_pd(_mm256_setzero_pd(), s)));
  } else {
    return ExpOfNonPositive(_mm256_mul_pd(squared_distance, scale));
  }
}

template <KernelType kKernel>
void Values(const GpOptions& options, double point_x, double point_y, const double* cell_x,
            const double* cell_y, int count, double* values) {
  const double inverse_length = 1.0 / options.length_scale_m;
  const __m256d scale =
      _mm256_set1_pd(kKernel == KernelType::kMatern52 ? std::sqrt(5.0) * inverse_length
                                                      : -0.5 * inverse_length * inverse_length);
  const __m256d variance = _mm256_set1_pd(options.signal_variance);
  int j = 0;
  for (; j + 4 <= count; j += 4) {
    const __m256d dx = _mm256_sub_pd(_mm256_loadu_pd(cell_x + j), _mm256_set1_pd(point_x));
    const __m256d dy = _mm256_sub_pd(_mm256_loadu_pd(cell_y + j), _mm256_set1_pd(point_y));
    const __m256d squared = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
    _mm256_storeu_pd(values + j, _mm256_mul_pd(variance, KernelDouble<kKernel>(squared, scale)));
  }
  if (j < count) {
    double padded_x[4] = {point_x, point_x, point_x, point_x};
    double padded_y[4] = {point_y, point_y, point_y, point_y};
    for (int k = j; k < count; ++k) {
      padded_x[k - j] = cell_x[k];
      padded_y[k - j] = cell_y[k];
    }
    double block[4];
    Values<kKernel>(options, point_x, point_y, padded_x, padded_y, 4, block);
    for (int k = j; k < count; ++k) values[k] = block[k - j];
  }
}

}  // namespace

void KernelValues(const GpOptions& options, double point_x, double point_y, const double* cell_x,
                  const double* cell_y, int count, double* values) {
  if (options.kernel == KernelType::kMatern52) {
    Values<KernelType::kMatern52>(options, point_x, point_y, cell_x, cell_y, count, values);
  } else {
    Values<KernelType::kRbf>(options, point_x, point_y, cell_x, cell_y, count, values);
  }
}

void KernelSumsAlongRow(const GpOptions& options, const WeightedPoints& points, const float* cell_x,
                        int count, float cell_y, double* sums) {
  if (options.kernel == KernelType::kMatern52) {
    Sums<KernelType::kMatern52>(options, points, cell_x, count, cell_y, sums);
  } else {
    Sums<KernelType::kRbf>(options, points, cell_x, count, cell_y, sums);
  }
}

}  // namespace sceam::detail
