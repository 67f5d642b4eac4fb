#include "magav/sim/simulated_device.h"

namespace magav::sim {

SimulatedDevice::SimulatedDevice(const CorePreset& preset, uint64_t seed)
    : sensor_(preset, seed),
      firmware_(sensor_.config(), sensor_.drive(), sensor_.captures(), sensor_.clock(), link_),
      init_status_(firmware_.Init()) {}

void SimulatedDevice::Step() {
  sensor_.clock().Advance();
  firmware_.Poll();
}

}  // namespace magav::sim
