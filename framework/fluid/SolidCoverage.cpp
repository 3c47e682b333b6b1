#include "framework/fluid/SolidCoverage.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "framework/core/Threads.hpp"

namespace oobleck::fluid {

SolidCoverage::SolidCoverage(std::size_t cells, std::array<int, 3> n, std::array<bool, 3> periodic, SolidOperator op)
    : op_(op),
      n_(n),
      periodic_(periodic),
      weight_(cells + kPackWidth, 0.0f),
      owner_(cells + kPackWidth, 0),
      packs_(cells / kPackWidth + 1),
      stale_(packs_.size(), 0) {}

void SolidCoverage::refresh() {
  // Each pack from its own cells alone: any schedule gives the same packs.
#pragma omp parallel for schedule(static) if (stale_list_.size() > 256)
  for (std::size_t k = 0; k < stale_list_.size(); ++k) refresh_pack(static_cast<std::size_t>(stale_list_[k]));
  stale_list_.clear();
}

void SolidCoverage::refresh_pack(std::size_t p) {
  constexpr int kSolids = PackSolids::kSolids;
  PackSolids pack;
  // The pack's slot of solid s, a new one if there is room; -1 if not.
  auto slot_of = [&](std::int32_t s) {
    int slot = 0;
    while (slot < pack.count && pack.solid[slot] != s) ++slot;
    if (slot == kSolids) return -1;
    if (slot == pack.count) pack.solid[pack.count++] = s;
    return slot;
  };
  for (int l = 0; l < kPackWidth; ++l) {
    const std::size_t c = p * kPackWidth + static_cast<std::size_t>(l);
    if (weight_[c] == 0.0f) continue;
    const std::int32_t o = owner_[c];
    if (o >= 0) {
      if (const int slot = slot_of(o); slot >= 0)
        pack.weight[slot][l] = weight_[c];
      else
        pack.others |= static_cast<std::uint8_t>(1u << l);
      continue;
    }
    const SharedCell& cell = shared(o);
    float w[kSolids] = {};
    bool listed = true;  // every solid of the lane is one of the pack's
    for (int s = 0; s < cell.count; ++s) {
      const int slot = slot_of(cell.solid[s]);
      if (slot < 0)
        listed = false;
      else
        w[slot] = cell.weight[s];
    }
    if (listed)
      for (int slot = 0; slot < kSolids; ++slot) pack.weight[slot][l] = w[slot];
    else
      pack.others |= static_cast<std::uint8_t>(1u << l);
  }
  packs_[p] = pack;
  stale_[p] = 0;
}

void SolidCoverage::clear() {
  std::fill(weight_.begin(), weight_.end(), 0.0f);
  shared_.clear(), free_.clear();
  for (EntryShare& share : entry_shares_) share.free.clear();
  for (std::size_t p = 0; p < packs_.size(); ++p)
    if (packs_[p].count != 0) touch(p * kPackWidth);
}

void LoadPool::first_touch(std::int32_t s) {
  const auto i = static_cast<std::size_t>(s);
  stamp_[i] = sweep_;
  slot_[i] = static_cast<std::int32_t>(touched_.size());
  touched_.push_back(s);
  if (loads_.size() < touched_.size()) loads_.emplace_back();
  loads_[static_cast<std::size_t>(slot_[i])] = SolidLoad{};
}

void SolidCoverage::resize_solids(std::size_t n, int threads) {
  motion_.assign(n, {});
  loads_.assign(static_cast<std::size_t>(std::max(threads, 1)), {});
  for (LoadPool& pool : loads_) pool.resize(n);
}

std::size_t SolidCoverage::new_shared() {
  if (!free_.empty()) {
    const std::size_t k = free_.back();
    free_.pop_back();
    return k;
  }
  shared_.emplace_back();
  return shared_.size() - 1;
}

template <class NewRecord>
bool SolidCoverage::enter(std::size_t c, std::int32_t solid, float weight, std::vector<SharedCell>& records,
                          NewRecord new_record) {
  if (weight_[c] == 0.0f) {
    weight_[c] = weight;
    owner_[c] = solid;
    return true;
  }
  SharedCell* record;
  if (owner_[c] >= 0) {  // a second solid: the cell becomes shared
    const std::size_t k = new_record();
    record = &records[k];
    record->count = 1;
    record->solid[0] = owner_[c];
    record->weight[0] = weight_[c];
    owner_[c] = -1 - static_cast<std::int32_t>(k);
  } else {
    record = &records[static_cast<std::size_t>(-1 - owner_[c])];
  }
  if (record->count == SharedCell::kMaxSolids) return false;
  int k = record->count++;
  for (; k > 0 && record->solid[k - 1] > solid; --k) {
    record->solid[k] = record->solid[k - 1];
    record->weight[k] = record->weight[k - 1];
  }
  record->solid[k] = solid;
  record->weight[k] = weight;
  weight_[c] = static_cast<float>(record->total());
  return true;
}

namespace {

[[noreturn]] void refuse_full_cell() {
  throw std::runtime_error("solid coverage: more than " + std::to_string(SharedCell::kMaxSolids) +
                           " bodies cover one lattice cell; the bodies overlap far more than contacts allow");
}

}  // namespace

void SolidCoverage::cover(std::ptrdiff_t cell, std::int32_t solid, float weight) {
  const auto c = static_cast<std::size_t>(cell);
  touch(c);
  if (!enter(c, solid, weight, shared_, [&] { return new_shared(); })) refuse_full_cell();
}

void SolidCoverage::cover_all(std::size_t n, const std::function<std::span<const CellCover>(std::size_t)>& covers_of) {
  if (!shared_.empty()) throw std::logic_error("SolidCoverage::cover_all: the coverage is not cleared");
#pragma omp parallel
  {
    EntryShare& mine = begin_share();
    const std::size_t threads = entry_shares_.size(), t = static_cast<std::size_t>(thread_id());
    for (std::size_t s = 0; s < n && !mine.full; ++s)
      for (const CellCover& cover : covers_of(s)) {
        const auto c = static_cast<std::size_t>(cover.cell);
        if (!mine.holds(c)) continue;
        touch(c, mine.stale);
        auto new_record = [&] {
          mine.records.emplace_back(), mine.cells.push_back(c);
          return mine.records.size() - 1;
        };
        if (!enter(c, static_cast<std::int32_t>(s), cover.weight, mine.records, new_record)) mine.full = true;
      }
#pragma omp barrier
    // The threads' records one after the other in shared_, their cells pointed at them.
    std::size_t offset = 0;
    for (std::size_t u = 0; u < t; ++u) offset += entry_shares_[u].records.size();
#pragma omp single
    {
      std::size_t total = 0;
      for (std::size_t u = 0; u < threads; ++u) total += entry_shares_[u].records.size();
      // Room for the records the bodies' later moves add, so that the step
      // loop does not copy them all to a larger block (a 20-step bench read
      // +0.4 ms per step from that one copy).
      shared_.reserve(2 * total);
      shared_.resize(total);
      for (std::size_t u = 0; u < threads; ++u)
        stale_list_.insert(stale_list_.end(), entry_shares_[u].stale.begin(), entry_shares_[u].stale.end());
    }
    for (std::size_t k = 0; k < mine.records.size(); ++k) {
      shared_[offset + k] = mine.records[k];
      owner_[mine.cells[k]] = -1 - static_cast<std::int32_t>(offset + k);
    }
  }
  refuse_if_full();
}

SolidCoverage::EntryShare& SolidCoverage::begin_share() {
  const auto threads = static_cast<std::size_t>(team_size()), t = static_cast<std::size_t>(thread_id());
#pragma omp single
  {
    // A smaller team than last time: the shares it drops give their records back.
    for (std::size_t u = threads; u < entry_shares_.size(); ++u)
      free_.insert(free_.end(), entry_shares_[u].free.begin(), entry_shares_[u].free.end());
    entry_shares_.resize(threads);
  }
  EntryShare& mine = entry_shares_[t];
  mine.records.clear(), mine.cells.clear(), mine.stale.clear(), mine.entering = 0, mine.full = false;
  mine.first = packs_.size() * t / threads * kPackWidth, mine.last = packs_.size() * (t + 1) / threads * kPackWidth;
  return mine;
}

void SolidCoverage::refuse_if_full() const {
  for (const EntryShare& share : entry_shares_)
    if (share.full) refuse_full_cell();
}

void SolidCoverage::uncover(std::ptrdiff_t cell, std::int32_t solid) {
  const auto c = static_cast<std::size_t>(cell);
  touch(c);
  leave(c, solid, [&](std::size_t k) { free_.push_back(k); });
}

template <class FreeRecord>
void SolidCoverage::leave(std::size_t c, std::int32_t solid, FreeRecord free_record) {
  if (owner_[c] >= 0) {
    weight_[c] = 0.0f;
    return;
  }
  const auto k = static_cast<std::size_t>(-1 - owner_[c]);
  SharedCell& record = shared_[k];
  int at = 0;
  while (at < record.count && record.solid[at] != solid) ++at;
  for (--record.count; at < record.count; ++at) {
    record.solid[at] = record.solid[at + 1];
    record.weight[at] = record.weight[at + 1];
  }
  if (record.count == 1) {  // back to a cell of one solid
    owner_[c] = record.solid[0];
    weight_[c] = record.weight[0];
    free_record(k);
  } else {
    weight_[c] = static_cast<float>(record.total());
  }
}

void SolidCoverage::prefetch(std::span<const CellCover> cells, std::size_t k, const EntryShare& mine) const {
  constexpr std::size_t kAhead = 16;  // cells; a sphere of radius 4 has ~400, ~10 per row
  if (k + kAhead < cells.size()) {
    const auto c = static_cast<std::size_t>(cells[k + kAhead].cell);
    if (mine.holds(c))
      __builtin_prefetch(&owner_[c], 1), __builtin_prefetch(&weight_[c], 1),
          __builtin_prefetch(&stale_[c / kPackWidth], 1);
  }
  if (k + kAhead / 2 < cells.size()) {
    const auto c = static_cast<std::size_t>(cells[k + kAhead / 2].cell);
    const std::int32_t o = mine.holds(c) ? owner_[c] : 0;
    if (o < 0 && static_cast<std::size_t>(-1 - o) < shared_.size()) __builtin_prefetch(&shared(o), 1);
  }
}

void SolidCoverage::replace(std::span<const std::int32_t> solids, const CoversOf& leaving, const CoversOf& entering) {
#pragma omp parallel
  {
    EntryShare& mine = begin_share();
    auto mine_to_do = [&](const CellCover& cover) { return mine.holds(static_cast<std::size_t>(cover.cell)); };
    // Each thread holds as many free records as it enters cells, the most
    // it can make shared (the cells it leaves give it more); the rest go back.
    for (const std::int32_t s : solids)
      for (const CellCover& cover : entering(s)) mine.entering += mine_to_do(cover);
#pragma omp barrier
#pragma omp single
    {
      for (EntryShare& share : entry_shares_)
        for (; share.free.size() > share.entering; share.free.pop_back()) free_.push_back(share.free.back());
      for (EntryShare& share : entry_shares_) {
        for (; share.free.size() < share.entering && !free_.empty(); free_.pop_back())
          share.free.push_back(free_.back());
        while (share.free.size() < share.entering) share.free.push_back(shared_.size()), shared_.emplace_back();
      }
    }
    auto take_record = [&] {
      const std::size_t k = mine.free.back();
      mine.free.pop_back();
      return k;
    };
    for (const std::int32_t s : solids) {
      const std::span<const CellCover> out = leaving(s), in = entering(s);
      for (std::size_t k = 0; k < out.size(); ++k)
        if (mine_to_do(out[k])) {
          prefetch(out, k, mine);
          const auto c = static_cast<std::size_t>(out[k].cell);
          touch(c, mine.stale);
          leave(c, s, [&](std::size_t r) { mine.free.push_back(r); });
        }
      for (std::size_t k = 0; k < in.size() && !mine.full; ++k)
        if (mine_to_do(in[k])) {
          prefetch(in, k, mine);
          const auto c = static_cast<std::size_t>(in[k].cell);
          touch(c, mine.stale);
          if (!enter(c, s, in[k].weight, shared_, take_record)) mine.full = true;
        }
    }
    // The packs it changed, while their cells are in this core's cache.
    if (!mine.full)
      for (const std::int32_t p : mine.stale) refresh_pack(static_cast<std::size_t>(p));
  }
  refuse_if_full();
}

double SolidCoverage::mean_velocity(std::ptrdiff_t cell, int x, int y, int z, double u[3]) const {
  u[0] = u[1] = u[2] = 0.0;
  const auto c = static_cast<std::size_t>(cell);
  if (weight_[c] == 0.0f) return 0.0;
  double arm[3];
  if (owner_[c] >= 0) {
    arm_and_velocity(static_cast<std::size_t>(owner_[c]), x, y, z, arm, u);
    return weight_[c];
  }
  const SharedCell& record = shared(owner_[c]);
  double total = 0.0;
  for (int k = 0; k < record.count; ++k) {
    double us[3];
    arm_and_velocity(static_cast<std::size_t>(record.solid[k]), x, y, z, arm, us);
    for (int a = 0; a < 3; ++a) u[a] += record.weight[k] * us[a];
    total += record.weight[k];
  }
  for (int a = 0; a < 3; ++a) u[a] /= total;
  return std::min(total, 1.0);
}

}  // namespace oobleck::fluid
