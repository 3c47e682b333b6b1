#include "framework/contacts/Coordination.hpp"

namespace oobleck::contacts {

Coordination coordination(const ContactStore& store, const bodies::Bodies& b, int least, std::vector<int>& count) {
  const std::size_t n = b.size();
  Coordination z;
  if (n == 0) return z;
  auto body_of = [&](int s) { return static_cast<std::size_t>(b.body[static_cast<std::size_t>(s)]); };
  auto contact = [&](std::size_t p) { return store.force_normal[p].squaredNorm() > 0.0; };
  count.assign(n, 0);
  for (std::size_t p = 0; p < store.size(); ++p)
    if (store.frictional[p]) count[body_of(store.sphere_i[p])] = count[body_of(store.sphere_j[p])] = 1;
  for (const int c : count) z.frictional_bodies += c;
  count.assign(n, 0);
  long& contacts = z.contacts;
  for (std::size_t p = 0; p < store.size(); ++p) {
    z.frictional += store.frictional[p];
    if (contact(p)) ++count[body_of(store.sphere_i[p])], ++count[body_of(store.sphere_j[p])], ++contacts;
  }
  z.all = 2.0 * static_cast<double>(contacts) / static_cast<double>(n);
  // Peel rattlers until every body left has `least` contacts among the others.
  long kept_contacts = contacts;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (count[k] < 0 || count[k] >= least) continue;
      count[k] = -1;  // removed
      ++z.rattlers;
      changed = true;
      for (int s = b.first_sphere[k]; s < b.first_sphere[k] + b.number_of_spheres[k]; ++s)
        for (int e = store.sphere_offset[static_cast<std::size_t>(s)];
             e < store.sphere_offset[static_cast<std::size_t>(s) + 1]; ++e) {
          const int entry = store.sphere_pairs[static_cast<std::size_t>(e)];
          const auto p = static_cast<std::size_t>(entry >> 1);
          if (!contact(p)) continue;
          const std::size_t partner = body_of((entry & 1) == 0 ? store.sphere_j[p] : store.sphere_i[p]);
          if (count[partner] < 0) continue;  // already gone: the contact was taken off then
          --count[partner];
          --kept_contacts;
        }
    }
  }
  const long kept = static_cast<long>(n) - z.rattlers;
  z.backbone = kept > 0 ? 2.0 * static_cast<double>(kept_contacts) / static_cast<double>(kept) : 0.0;
  return z;
}

}  // namespace oobleck::contacts
