#include "framework/fluid/StreamCollide.hpp"

#include <unistd.h>
#include <stdexcept>
#include <type_traits>

namespace oobleck::fluid {
namespace {

/// Below this many cells a sweep is cheaper on one thread than forking a team.
constexpr std::size_t kParallelCells = 4096;

/// True when some cell of the pack starting at `weight` is covered by a solid.
inline bool any_covered(const double* weight) {
  for (int l = 0; l < kPackWidth; ++l)
    if (weight[l] > 0.0) return true;
  return false;
}

/// Streaming (non-temporal) stores pay off only when the two buffers do not
/// fit in the last-level cache; below that they would evict useful lines.
bool stream_stores(const Lattice& lat) {
  long cache = sysconf(_SC_LEVEL3_CACHE_SIZE);
  if (cache <= 0) cache = 32L << 20;
  const double bytes = 2.0 * static_cast<double>(lat.stride()) * lat.stencil().q * sizeof(double);
  return bytes > 2.0 * static_cast<double>(cache);
}

/// Software prefetch distance along x, in cells: with 2Q streams in flight the
/// hardware prefetchers fall behind; 32 cells (4 lines) ahead measured best
/// (+15-20% on 128^3, `oobleck bench fluid`).
constexpr int kPrefetchCells = 32;

template <class S, bool Forced, bool Streaming, int Solid>
void sweep(Lattice& lat, const Relaxation& r, bool wrap_x) {
  constexpr int Q = S::Q;
  constexpr int W = kPackWidth;
  const double* src = lat.current();
  double* dst = lat.next();
  const std::size_t stride = lat.stride();
  const double* from[Q];  // from[q][i]: population q arriving at cell i
  double* to[Q];
  for (int q = 0; q < Q; ++q) {
    from[q] = src + static_cast<std::size_t>(q) * stride - lat.offset(q);
    to[q] = dst + static_cast<std::size_t>(q) * stride;
  }
  const auto [nx, ny, nz] = lat.cells();
  const double fx = lat.model().body_force.x(), fy = lat.model().body_force.y(), fz = lat.model().body_force.z();
  SolidCoverage* coverage = lat.solid();

  // Per-cell solid inputs and outputs (SolidCoverage.hpp), as packs or single cells.
  // B = min(sum B_s, 1) and the mean solid velocity sum B_s u_s / sum B_s (0 in pure fluid);
  // returns 1 / sum B_s (1 in pure fluid).
  auto load_solid = [&](auto& cell, std::ptrdiff_t i) {
    using T = std::remove_reference_t<decltype(cell.weight)>;
    const T total = load<T>(coverage->weight() + i);
    const T inverse = 1.0 / (total > 0.0 ? total : T{} + 1.0);
    cell.weight = total < 1.0 ? total : T{} + 1.0;
    cell.ux = load<T>(coverage->weighted_velocity(0) + i) * inverse;
    cell.uy = load<T>(coverage->weighted_velocity(1) + i) * inverse;
    cell.uz = load<T>(coverage->weighted_velocity(2) + i) * inverse;
    return inverse;
  };
  // The shares G = F / sum B_s + K u_mean and K = k rho (k = 2 for SC3, else 1).
  auto store_solid = [&](const auto& cell, const auto& inverse, std::ptrdiff_t i) {
    const auto rate = (Solid == 3 ? 2.0 : 1.0) * cell.rho;
    store(coverage->share(0) + i, cell.fx * inverse + rate * cell.ux);
    store(coverage->share(1) + i, cell.fy * inverse + rate * cell.uy);
    store(coverage->share(2) + i, cell.fz * inverse + rate * cell.uz);
    store(coverage->share_rate() + i, rate);
  };

  // A pack or a single cell; the solid term only where some cell is covered.
  auto collide = [&](auto* f, std::ptrdiff_t i, bool covered) {
    using T = std::remove_pointer_t<decltype(f)>;
    if (!covered) return collide_trt<S, Forced>(f, r, fx, fy, fz);
    SolidCell<T> cell;
    const T inverse = load_solid(cell, i);
    collide_trt<S, Forced, Solid>(f, r, fx, fy, fz, &cell);
    store_solid(cell, inverse, i);
  };

  // Periodic x, written while the values are in registers: populations
  // leaving through x = n_x - 1 towards +x reappear in the ghost x = -1 of
  // the same row, those leaving x = 0 towards -x in the ghost x = n_x.
  auto wrap_first = [&](std::ptrdiff_t row, auto lane) {
    static_for<0, Q>([&](auto q) {
      if constexpr (S::c[q][0] == -1) to[q][row + nx] = lane(q);
    });
  };
  auto wrap_last = [&](std::ptrdiff_t row, auto lane) {
    static_for<0, Q>([&](auto q) {
      if constexpr (S::c[q][0] == 1) to[q][row - 1] = lane(q);
    });
  };

#pragma omp parallel if (lat.interior_cells() >= kParallelCells)
  {
#pragma omp for collapse(2) schedule(static) nowait
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::ptrdiff_t row = lat.index(0, y, z);  // 64-byte aligned (Lattice)
        int x = 0;
        for (; x + W <= nx; x += W) {
          const std::ptrdiff_t i = row + x;
          Pack f[Q];
          static_for<0, Q>([&](auto q) { __builtin_prefetch(from[q] + i + kPrefetchCells, 0, 0); });
          static_for<0, Q>([&](auto q) { f[q] = load<Pack>(from[q] + i); });
          collide(f, i, Solid != 0 && any_covered(coverage->weight() + i));
          if constexpr (Streaming)
            static_for<0, Q>([&](auto q) { store_streaming(to[q] + i, f[q]); });
          else
            static_for<0, Q>([&](auto q) { store(to[q] + i, f[q]); });
          if (wrap_x && x == 0) wrap_first(row, [&](int q) { return f[q][0]; });
          if (wrap_x && x + W == nx) wrap_last(row, [&](int q) { return f[q][W - 1]; });
        }
        for (; x < nx; ++x) {
          const std::ptrdiff_t i = row + x;
          double f[Q];
          static_for<0, Q>([&](auto q) { f[q] = from[q][i]; });
          collide(f, i, Solid != 0 && coverage->weight()[i] > 0.0);
          static_for<0, Q>([&](auto q) { to[q][i] = f[q]; });
          if (wrap_x && x == 0) wrap_first(row, [&](int q) { return f[q]; });
          if (wrap_x && x == nx - 1) wrap_last(row, [&](int q) { return f[q]; });
        }
      }
    if constexpr (Streaming) fence_streaming_stores();
  }
}

template <class S, int Solid>
void sweep_solid(Lattice& lat, const Relaxation& r, bool wrap_x) {
  const bool forced = !lat.model().body_force.isZero();
  const bool streaming = stream_stores(lat) && lat.cells()[0] % kPackWidth == 0;
  if (forced)
    streaming ? sweep<S, true, true, Solid>(lat, r, wrap_x) : sweep<S, true, false, Solid>(lat, r, wrap_x);
  else
    streaming ? sweep<S, false, true, Solid>(lat, r, wrap_x) : sweep<S, false, false, Solid>(lat, r, wrap_x);
}

template <class S>
void sweep_stencil(Lattice& lat, const Relaxation& r, bool wrap_x) {
  if (!lat.solid()) return sweep_solid<S, 0>(lat, r, wrap_x);
  switch (lat.solid()->op()) {
    case SolidOperator::sc1:
      return sweep_solid<S, 1>(lat, r, wrap_x);
    case SolidOperator::sc2:
      return sweep_solid<S, 2>(lat, r, wrap_x);
    case SolidOperator::sc3:
      return sweep_solid<S, 3>(lat, r, wrap_x);
  }
}

}  // namespace

void stream_collide(Lattice& lattice, const Relaxation& relaxation, bool wrap_x) {
  switch (lattice.stencil().q) {
    case D3Q19::Q:
      sweep_stencil<D3Q19>(lattice, relaxation, wrap_x);
      break;
    case D3Q27::Q:
      sweep_stencil<D3Q27>(lattice, relaxation, wrap_x);
      break;
    default:
      throw std::logic_error("stream_collide: no kernel for stencil " + lattice.stencil().name);
  }
}

}  // namespace oobleck::fluid
