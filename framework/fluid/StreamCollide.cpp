#include "framework/fluid/StreamCollide.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <type_traits>

#include "framework/core/Threads.hpp"
#include "framework/fluid/SolidExchange.hpp"

namespace oobleck::fluid {
namespace {

/// Below this many cells a sweep is cheaper on one thread than forking a team.
constexpr std::size_t kParallelCells = 4096;

/// Software prefetch distance along x: with 2Q streams in flight the
/// hardware prefetchers fall behind; 4 lines ahead (32 double cells)
/// measured best (+15-20% on 128^3, `oobleck bench fluid`).
constexpr int kPrefetchBytes = 256;
/// The prefetches fill L2 (and the levels below it; GCC's locality 2, T1 on
/// x86), not L1 alone: a non-temporal prefetch holds one of a core's few L1
/// fill buffers until its line arrives, which on an Intel Xeon (AVX-512,
/// AMX) capped one core at 28 MLUPS; through L2's deeper queue it swept at
/// 50-54 (`oobleck bench fluid --size 96`, 47 -> 82 % of the roofline).
constexpr int kPrefetchLocality = 2;

/// Packs per chunk of a row in the sweep with solids: the chunk's solid
/// inputs, then its collisions, then its deposits. One pack at a time keeps
/// a chunk's state in registers: on an AVX-512 Intel Xeon it sweeps 12 %
/// faster than chunks of 2 or 8 (`tools/bench_ab --runs 6`).
constexpr int kChunkPacks = 1;

/// A pack of f_q read from the stored populations at p (Precision.hpp).
template <class P, double w>
inline __attribute__((always_inline)) Pack load_f(const P* p) {
  if constexpr (Stored<P>::kDeviation)
    return widen(p) + w;
  else
    return load<Pack>(p);
}

/// A pack of f_q stored at p, with streaming stores or not.
template <bool Streaming, class P>
inline __attribute__((always_inline)) void store_f(P* p, const Pack& f, double w) {
  if constexpr (Stored<P>::kDeviation) {
    if constexpr (Streaming)
      store_streaming(p, f - w);
    else
      narrow(p, f - w);
  } else if constexpr (Streaming) {
    store_streaming(p, f);
  } else {
    store(p, f);
  }
}

/// `flatten` inlines everything a sweep calls (the unrolled lambdas of the
/// collision and the lane sums included): GCC's limits otherwise depend on
/// -march, and with -march=native on an Intel Xeon that GCC 12 takes for
/// rocketlake it called the lane sums out of line, spilling every pack
/// around each call (-4 % on the coupled sweep, `tools/bench_ab`). The
/// sanitized builds leave it out: instrumented, the 64 flattened sweeps
/// take GCC ten minutes, and their speed does not matter there.
#if defined(OOBLECK_SANITIZED)
#define OOBLECK_FLATTEN
#else
#define OOBLECK_FLATTEN __attribute__((flatten))
#endif

/// The sweep over the interior cells, populations stored as P.
template <class P, class S, bool Forced, bool Streaming, SolidOperator Solid>
OOBLECK_FLATTEN void sweep(Lattice& lat, const Relaxation& r, bool wrap_x) {
  constexpr int Q = S::Q;
  constexpr int W = kPackWidth;
  constexpr int kPrefetchCells = kPrefetchBytes / sizeof(P);
  using Store = Stored<P>;
  const P* src = lat.current<P>();
  P* dst = lat.next<P>();
  const std::size_t stride = lat.stride();
  const P* from[Q];  // from[q][i]: population q arriving at cell i
  P* to[Q];
  for (int q = 0; q < Q; ++q) {
    from[q] = src + static_cast<std::size_t>(q) * stride - lat.offset(q);
    to[q] = dst + static_cast<std::size_t>(q) * stride;
  }
  const int nx = lat.cells()[0], ny = lat.cells()[1], nz = lat.cells()[2];
  const double fx = lat.model().body_force.x(), fy = lat.model().body_force.y(), fz = lat.model().body_force.z();
  SolidCoverage* coverage = lat.solid();

  // One cell of a row's tail; the solid term where it is covered, its
  // momentum deposited on the solids (SolidExchange.hpp) in `loads`.
  auto collide_cell = [&](double* f, std::ptrdiff_t i, int x, int y, int z, LoadPool* loads) {
    if constexpr (Solid != SolidOperator::none) {
      SolidCell<double> cell;
      SolidExchange<double, Solid> exchange;
      if (exchange.gather(*coverage, i, x, y, z, cell)) {
        collide_trt<S, Forced, Solid>(f, r, fx, fy, fz, &cell);
        exchange.deposit(*coverage, i, x, y, z, cell, *loads);
        return;
      }
    }
    collide_trt<S, Forced>(f, r, fx, fy, fz);
  };

  // Periodic x, written while the values are in registers: populations
  // leaving through x = n_x - 1 towards +x reappear in the ghost x = -1 of
  // the same row, those leaving x = 0 towards -x in the ghost x = n_x.
  auto wrap_first = [&](std::ptrdiff_t row, auto lane) {
    static_for<0, Q>([&](auto q) {
      if constexpr (S::c[q][0] == -1) to[q][row + nx] = Store::store(lane(q), S::w[q]);
    });
  };
  auto wrap_last = [&](std::ptrdiff_t row, auto lane) {
    static_for<0, Q>([&](auto q) {
      if constexpr (S::c[q][0] == 1) to[q][row - 1] = Store::store(lane(q), S::w[q]);
    });
  };

#pragma omp parallel if (lat.interior_cells() >= kParallelCells)
  {
    // Each thread sums the solids' loads in its own pool.
    LoadPool* loads = nullptr;
    if constexpr (Solid != SolidOperator::none) {
      loads = &coverage->loads(thread_id());
      loads->begin();
      if (thread_id() == 0) coverage->set_load_threads(team_size());
    }
    // A row goes in chunks of packs: first the solids' inputs of the chunk,
    // then its collisions, then the deposits, each loop with its own values
    // in registers.
    [[maybe_unused]] SolidExchange<Pack, Solid> exchange[kChunkPacks];
    [[maybe_unused]] SolidCell<Pack> cells[kChunkPacks];
    [[maybe_unused]] bool covered[kChunkPacks];
#pragma omp for collapse(2) schedule(static) nowait
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::ptrdiff_t row = lat.index(0, y, z);  // 64-byte aligned (Lattice)
        int x = 0;
        while (x + W <= nx) {
          const int start = x, packs = std::min(kChunkPacks, (nx - x) / W);
          if constexpr (Solid != SolidOperator::none)
            for (int p = 0; p < packs; ++p)
              covered[p] = exchange[p].gather(*coverage, row + start + p * W, start + p * W, y, z, cells[p]);
          for (int p = 0; p < packs; ++p, x += W) {
            const std::ptrdiff_t i = row + x;
            Pack f[Q];
            static_for<0, Q>([&](auto q) { __builtin_prefetch(from[q] + i + kPrefetchCells, 0, kPrefetchLocality); });
            // PackSolids take 112 bytes per pack, so they are fetched further ahead.
            if constexpr (Solid != SolidOperator::none)
              __builtin_prefetch(coverage->packs() + (i + kPrefetchBytes / sizeof(double) * 4) / W, 0,
                                 kPrefetchLocality);
            static_for<0, Q>([&](auto q) { f[q] = load_f<P, S::w[q]>(from[q] + i); });
            if (Solid != SolidOperator::none && covered[p])
              collide_trt<S, Forced, Solid>(f, r, fx, fy, fz, &cells[p]);
            else
              collide_trt<S, Forced>(f, r, fx, fy, fz);
            static_for<0, Q>([&](auto q) { store_f<Streaming>(to[q] + i, f[q], S::w[q]); });
            if (wrap_x && x == 0) wrap_first(row, [&](int q) { return f[q][0]; });
            if (wrap_x && x + W == nx) wrap_last(row, [&](int q) { return f[q][W - 1]; });
          }
          if constexpr (Solid != SolidOperator::none)
            for (int p = 0; p < packs; ++p)
              if (covered[p])
                exchange[p].deposit(*coverage, row + start + p * W, start + p * W, y, z, cells[p], *loads);
        }
        for (; x < nx; ++x) {
          const std::ptrdiff_t i = row + x;
          double f[Q];
          static_for<0, Q>([&](auto q) { f[q] = Store::value(from[q][i], S::w[q]); });
          collide_cell(f, i, x, y, z, loads);
          static_for<0, Q>([&](auto q) { to[q][i] = Store::store(f[q], S::w[q]); });
          if (wrap_x && x == 0) wrap_first(row, [&](int q) { return f[q]; });
          if (wrap_x && x == nx - 1) wrap_last(row, [&](int q) { return f[q]; });
        }
      }
    if constexpr (Streaming) fence_streaming_stores();
  }
}

template <class P, class S, SolidOperator Solid>
void sweep_solid(Lattice& lat, const Relaxation& r, bool wrap_x) {
  const bool forced = !lat.model().body_force.isZero();
  const bool streaming = lat.store_choice().streaming();
  if (forced)
    streaming ? sweep<P, S, true, true, Solid>(lat, r, wrap_x) : sweep<P, S, true, false, Solid>(lat, r, wrap_x);
  else
    streaming ? sweep<P, S, false, true, Solid>(lat, r, wrap_x) : sweep<P, S, false, false, Solid>(lat, r, wrap_x);
}

template <class P, class S>
void sweep_stencil(Lattice& lat, const Relaxation& r, bool wrap_x) {
  switch (lat.solid() ? lat.solid()->op() : SolidOperator::none) {
    case SolidOperator::none:
      return sweep_solid<P, S, SolidOperator::none>(lat, r, wrap_x);
    case SolidOperator::sc1:
      return sweep_solid<P, S, SolidOperator::sc1>(lat, r, wrap_x);
    case SolidOperator::sc2:
      return sweep_solid<P, S, SolidOperator::sc2>(lat, r, wrap_x);
    case SolidOperator::sc3:
      return sweep_solid<P, S, SolidOperator::sc3>(lat, r, wrap_x);
  }
}

template <class P>
void sweep_precision(Lattice& lat, const Relaxation& r, bool wrap_x) {
  switch (lat.stencil().q) {
    case D3Q19::Q:
      return sweep_stencil<P, D3Q19>(lat, r, wrap_x);
    case D3Q27::Q:
      return sweep_stencil<P, D3Q27>(lat, r, wrap_x);
    default:
      throw std::logic_error("stream_collide: no kernel for stencil " + lat.stencil().name);
  }
}

}  // namespace

void stream_collide(Lattice& lattice, const Relaxation& relaxation, bool wrap_x) {
  const auto start = std::chrono::steady_clock::now();
  with_precision(lattice.precision(), [&](auto p) { sweep_precision<decltype(p)>(lattice, relaxation, wrap_x); });
  lattice.store_choice().record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace oobleck::fluid
