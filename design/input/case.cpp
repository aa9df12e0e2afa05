#include "input/case.hpp"

#include <memory>

namespace truckopt {

FreightCar CurveEntryCase::make_car() const {
  auto table = std::make_shared<const ContactTable>(contact_table, contact.flange_contact_angle);
  return FreightCar(vehicle, Track(track), table, run);
}

}  // namespace truckopt
