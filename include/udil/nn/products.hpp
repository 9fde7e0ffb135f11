#pragma once
/// @file
/// The three matrix products of an Mlp's passes, out = W x, out = W^T d and out += d x^T, on
/// column-major operands. Compiled for AVX-512, float products with at least 16 output rows and 8
/// columns run a register-tiled kernel (no packing: at RL sizes, 16-256 wide, the operands sit in
/// L1/L2; on a core whose FMA peak is 228 GFLOP/s (products benchmark, fma_peak) Eigen 3.4's packed
/// 48 x 4 kernel gave 94-140 GFLOP/s there, this one 183-208, docs/benchmarks-rl.md); everything
/// else is Eigen's product. Defining UDIL_NO_TILED_PRODUCTS keeps Eigen's product everywhere, as
/// before the kernel existed: a native build then repeats, bit for bit, results of native binaries
/// built before it (the shipped walker experts).

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>
#include <utility>

#if defined(__AVX512F__) && !defined(UDIL_NO_TILED_PRODUCTS)
#include <immintrin.h>
#endif

namespace udil::nn {

namespace detail {

#if defined(__AVX512F__) && !defined(UDIL_NO_TILED_PRODUCTS)
inline constexpr bool tiled_products = true;

// C (rows x cols, ldc) = or += A (rows x depth, lda, unit row stride) * B, where B(k, j) is
// b[k * b_depth + j * b_col]. A tile is P <= 3 packets of 16 rows by NR <= 8 columns, P * NR
// accumulators in zmm registers; `last` masks the rows of the final packet. The accumulators are
// indexed by a pack expansion, never by a loop variable: GCC 12 at -O3 kept a loop-indexed array
// on the stack and stored every accumulator after each FMA, which halved the kernel's speed.
template <int P, int NR, bool Accumulate>
inline void product_tile(std::ptrdiff_t depth, const float* a, std::ptrdiff_t lda, const float* b,
                         std::ptrdiff_t b_depth, std::ptrdiff_t b_col, float* c, std::ptrdiff_t ldc,
                         __mmask16 last) {
  static_assert(P >= 1 && P <= 3 && NR >= 1 && NR <= 8);
  const auto mask = [last](std::size_t p) {
    return p == P - 1 ? last : static_cast<__mmask16>(0xFFFF);
  };
  const auto run = [&]<std::size_t... I>(std::index_sequence<I...>) {
    // Accumulator I holds rows 16 (I % P) .. + 15 of column I / P.
    __m512 acc[P * NR] = {
        (Accumulate ? _mm512_maskz_loadu_ps(mask(I % P), c + (I / P) * ldc + 16 * (I % P))
                    : _mm512_setzero_ps())...};
    for (std::ptrdiff_t k = 0; k < depth; ++k) {
      const float* column = a + k * lda;
      const __m512 c0 = _mm512_maskz_loadu_ps(mask(0), column);
      const __m512 c1 = P > 1 ? _mm512_maskz_loadu_ps(mask(1), column + 16) : c0;
      const __m512 c2 = P > 2 ? _mm512_maskz_loadu_ps(mask(2), column + 32) : c0;
      const float* row = b + k * b_depth;
      ((acc[I] = _mm512_fmadd_ps(I % P == 0 ? c0 : (I % P == 1 ? c1 : c2),
                                 _mm512_set1_ps(row[(I / P) * b_col]), acc[I])),
       ...);
    }
    (_mm512_mask_storeu_ps(c + (I / P) * ldc + 16 * (I % P), mask(I % P), acc[I]), ...);
  };
  run(std::make_index_sequence<P * NR>{});
}

// One block of P packets of rows across all columns: tiles of 8 columns, then one narrower tile.
template <int P, bool Accumulate, int NR = 8>
inline void product_row_block(std::ptrdiff_t cols, std::ptrdiff_t depth, const float* a,
                              std::ptrdiff_t lda, const float* b, std::ptrdiff_t b_depth,
                              std::ptrdiff_t b_col, float* c, std::ptrdiff_t ldc, __mmask16 last) {
  if constexpr (NR == 8) {
    std::ptrdiff_t j = 0;
    for (; j + 8 <= cols; j += 8)
      product_tile<P, 8, Accumulate>(depth, a, lda, b + j * b_col, b_depth, b_col, c + j * ldc, ldc,
                                     last);
    if (j < cols)
      product_row_block<P, Accumulate, 7>(cols - j, depth, a, lda, b + j * b_col, b_depth, b_col,
                                          c + j * ldc, ldc, last);
  } else if constexpr (NR > 0) {
    if (cols == NR)
      product_tile<P, NR, Accumulate>(depth, a, lda, b, b_depth, b_col, c, ldc, last);
    else
      product_row_block<P, Accumulate, NR - 1>(cols, depth, a, lda, b, b_depth, b_col, c, ldc,
                                               last);
  }
}

// Rows in blocks of three packets (48); a remainder of four packets runs as two blocks of two, so
// a 64-row product is 32 + 32 rather than 48 + 16.
template <bool Accumulate>
inline void tiled_product(std::ptrdiff_t rows, std::ptrdiff_t cols, std::ptrdiff_t depth,
                          const float* a, std::ptrdiff_t lda, const float* b,
                          std::ptrdiff_t b_depth, std::ptrdiff_t b_col, float* c,
                          std::ptrdiff_t ldc) {
  const std::ptrdiff_t packets = (rows + 15) / 16;
  const auto tail = static_cast<unsigned>(rows % 16);
  for (std::ptrdiff_t p = 0; p < packets;) {
    const std::ptrdiff_t left = packets - p;
    const std::ptrdiff_t take = (left == 4 || left == 2) ? 2 : (left == 1 ? 1 : 3);
    const __mmask16 last = (p + take == packets && tail != 0)
                               ? static_cast<__mmask16>((1u << tail) - 1)
                               : static_cast<__mmask16>(0xFFFF);
    const float* ap = a + 16 * p;
    float* cp = c + 16 * p;
    if (take == 3)
      product_row_block<3, Accumulate>(cols, depth, ap, lda, b, b_depth, b_col, cp, ldc, last);
    else if (take == 2)
      product_row_block<2, Accumulate>(cols, depth, ap, lda, b, b_depth, b_col, cp, ldc, last);
    else
      product_row_block<1, Accumulate>(cols, depth, ap, lda, b, b_depth, b_col, cp, ldc, last);
    p += take;
  }
}
#else
inline constexpr bool tiled_products = false;
#endif

// Below 16 output rows a masked packet is mostly idle, below 8 columns the accumulators form too
// few independent chains: Eigen's product (or its matrix-vector path) is faster there.
template <class Scalar>
constexpr bool tiled_product_applies(Eigen::Index rows, Eigen::Index cols) {
  return tiled_products && std::is_same_v<Scalar, float> && rows >= 16 && cols >= 8;
}

// out (+)= a * B with B(k, j) = b[k * b_depth + j * b_col], `cols` columns, through the tiled
// kernel where it applies; false (nothing done) elsewhere. `a` and `out` column-major, unit inner
// stride.
template <bool Accumulate, class Out, class A, class Scalar>
bool try_tiled_product([[maybe_unused]] Out& out, const A& a, [[maybe_unused]] const Scalar* b,
                       [[maybe_unused]] std::ptrdiff_t b_depth,
                       [[maybe_unused]] std::ptrdiff_t b_col, Eigen::Index cols) {
  if (!tiled_product_applies<Scalar>(a.rows(), cols)) return false;
#if defined(__AVX512F__) && !defined(UDIL_NO_TILED_PRODUCTS)
  if constexpr (std::is_same_v<Scalar, float>)
    tiled_product<Accumulate>(a.rows(), cols, a.cols(), a.data(), a.outerStride(), b, b_depth,
                              b_col, out.data(), out.outerStride());
#endif
  return true;
}

}  // namespace detail

/// out = w * x. `out` must be sized (w.rows() x x.cols()) and alias neither operand; every
/// operand column-major with unit inner stride (a Matrix, a Map or a Ref of one).
template <class Out, class W, class X>
void multiply(Out&& out, const W& w, const X& x) {
  if (!detail::try_tiled_product<false>(out, w, x.data(), 1, x.outerStride(), x.cols()))
    out.noalias() = w * x;
}

/// out += d * x^T (a layer's weight gradient over a batch); shapes and layout as multiply().
template <class Out, class D, class X>
void add_product_transposed(Out&& out, const D& d, const X& x) {
  if (!detail::try_tiled_product<true>(out, d, x.data(), x.outerStride(), 1, x.rows()))
    out.noalias() += d * x.transpose();
}

/// out = w^T * d (a gradient passed back through a layer). The tiled kernel wants w^T's columns
/// contiguous, so w is first transposed into `scratch` (rows x cols copies against 2 rows x cols x
/// batch flops), which grows to the largest w it has held and is reused.
template <class Out, class W, class D, class Scalar>
void multiply_transposed(Out&& out, const W& w, const D& d,
                         Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& scratch) {
  if (!detail::tiled_product_applies<Scalar>(w.cols(), d.cols())) {
    out.noalias() = w.transpose() * d;
    return;
  }
  if (scratch.size() < w.size()) scratch.resize(w.size());
  Eigen::Map<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> transposed(scratch.data(),
                                                                              w.cols(), w.rows());
  transposed = w.transpose();
  detail::try_tiled_product<false>(out, transposed, d.data(), 1, d.outerStride(), d.cols());
}

}  // namespace udil::nn
