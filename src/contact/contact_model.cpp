#include "wheeltwin/contact/contact_model.hpp"

namespace wheeltwin::contact {

double geom_normal_force(const mjModel* m, const mjData* d, int geom) noexcept {
  double total = 0.0;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != geom && c.geom2 != geom) continue;
    if (c.efc_address < 0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    total += f[0];
  }
  return total;
}

}  // namespace wheeltwin::contact
