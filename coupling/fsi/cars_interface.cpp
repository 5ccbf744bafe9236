#include "coupling/fsi/cars_interface.hpp"

namespace hstsim::coupling::fsi {

namespace {
using V3 = std::array<double, 3>;
V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
}  // namespace

CarsAeroInterface::CarsAeroInterface(std::vector<vehicle::Car*> cars, const std::array<double, 3>& reference_point) : cars_(std::move(cars)) {
  for (vehicle::Car* c : cars_) {
    Item it;
    it.car = c;
    const vehicle::CarDescription& d = c->model().description();
    it.carbody = d.carbody;
    const vehicle::CarBody& b = d.bodies[static_cast<std::size_t>(d.carbody)];
    it.arm = {reference_point[0] - b.x0, reference_point[1], reference_point[2] - b.height};
    it.slot = c->attachedSlot("fsi");  // this interface's own attached-load slot
    items_.push_back(it);
  }
}

void CarsAeroInterface::readMotion(Vector& motion) const {
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Item& it = items_[k];
    const std::size_t i = 6 * static_cast<std::size_t>(it.carbody);
    const double* q = it.car->q().data() + i;
    const double* v = it.car->v().data() + i;
    const V3 th{q[3], q[4], q[5]}, dth{v[3], v[4], v[5]};
    const V3 u = cross(th, it.arm), du = cross(dth, it.arm);
    double* m = motion.data() + static_cast<Index>(k) * kMotionSize;
    for (int j = 0; j < 3; ++j) {
      m[j] = q[j] + u[static_cast<std::size_t>(j)];
      m[3 + j] = q[3 + j];
      m[6 + j] = v[j] + du[static_cast<std::size_t>(j)];
      m[9 + j] = v[3 + j];
    }
  }
}

void CarsAeroInterface::writeLoads(const Vector& loads) {
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const Item& it = items_[k];
    const double* l = loads.data() + static_cast<Index>(k) * kLoadSize;
    const double* q = it.car->q().data() + 6 * static_cast<std::size_t>(it.carbody);
    const V3 F{l[0], l[1], l[2]};
    // r_R − r_G with the carbody's displacement (R fixed to the nominal frame).
    const V3 r{it.arm[0] - q[0], it.arm[1] - q[1], it.arm[2] - q[2]};
    const V3 rf = cross(r, F);
    const V3 MG{l[3] + rf[0], l[4] + rf[1], l[5] + rf[2]};
    const V3 th{q[3], q[4], q[5]};
    const V3 tf = cross(th, F), tm = cross(th, MG);
    vehicle::BodyLoad& b = it.car->attachedLoad(it.slot)[static_cast<std::size_t>(it.carbody)];
    for (std::size_t j = 0; j < 3; ++j) {
      b[j] = F[j] - tf[j];
      b[3 + j] = MG[j] - tm[j];
    }
  }
}

}  // namespace hstsim::coupling::fsi
