// The firmware core on the model HAL, on the M4: the identity it reports (from the spec of the simulated
// device: "SIM-" and the seed in 11 hex digits, the ribbon preset's 4 kHz excitation), and a stream of
// consecutive samples near the preset's 48,000 nT field (per-sample noise 28.28 nT s^1/2 / sqrt(1 ms) = 894
// nT rms: +-10,000 nT is over 11 sigma).
#include <cstddef>
#include <cstdint>

#include "check.h"
#include "magav/firmware/magnetometer_firmware.h"
#include "magav/protocol/protocol.h"
#include "magav/sim/core_presets.h"
#include "magav/sim/packet_queue_link.h"
#include "magav/sim/simulated_sensor.h"
#include "tests.h"

namespace magav::apps {
namespace {

struct Rig {
  Rig() : sensor(sim::RibbonPreset(), 0x1234), firmware(sensor.config(), sensor.drive(), sensor.captures(), sensor.clock(), link) {}
  void Step() {
    sensor.clock().Advance();
    firmware.Poll();
  }
  sim::SimulatedSensor sensor;
  sim::PacketQueueLink<64> link;
  firmware::MagnetometerFirmware firmware;
};

Rig& TheRig() {
  static Rig rig;  // large: static storage, not the stack
  return rig;
}

bool Request(Rig& rig, size_t size, const uint8_t* packet, uint8_t* reply, size_t* reply_size) {
  if (!rig.link.HostSend(packet, size)) return false;
  for (int i = 0; i < 4; ++i) rig.firmware.Poll();
  *reply_size = rig.link.HostReceive(reply, protocol::kMaxPacketSize);
  return *reply_size != 0;
}

}  // namespace

void RunFirmwareChecks() {
  Rig& rig = TheRig();
  MAGAV_CHECK(rig.firmware.Init() == hal::Status::kOk);

  uint8_t request[protocol::kMaxPacketSize];
  uint8_t reply[protocol::kMaxPacketSize];
  size_t reply_size = 0;
  size_t size = protocol::EncodeIdentifyRequest(1, request, sizeof request);
  MAGAV_CHECK(Request(rig, size, request, reply, &reply_size));
  protocol::PacketView view{};
  protocol::IdentifyInfo info{};
  MAGAV_CHECK(protocol::DecodeExactPacket(reply, reply_size, &view) == protocol::DecodeStatus::kOk);
  MAGAV_CHECK(protocol::DecodeIdentifyReply(view, &info));
  const char expected_serial[] = "SIM-00000001234";
  bool serial_ok = true;
  for (size_t i = 0; i < sizeof expected_serial - 1; ++i) serial_ok = serial_ok && info.serial_number[i] == expected_serial[i];
  MAGAV_CHECK(serial_ok && info.serial_number[sizeof expected_serial - 1] == '\0');
  MAGAV_CHECK(info.simulated);
  MAGAV_CHECK(info.core_type == protocol::CoreType::kAmorphousRibbon);
  MAGAV_CHECK(info.excitation_hz == 4000);
  MAGAV_CHECK(info.current_rate_hz == 1000);

  size = protocol::EncodeStartRequest(2, request, sizeof request);
  MAGAV_CHECK(Request(rig, size, request, reply, &reply_size));

  // 2 s at 1 kHz, the host reading as it goes: consecutive indices, none dropped, fields near 48,000 nT.
  uint32_t next_index = 0;
  bool consecutive = true, plausible = true, no_drops = true;
  for (int step = 0; step < 2000; ++step) {
    rig.Step();
    while ((reply_size = rig.link.HostReceive(reply, sizeof reply)) != 0) {
      protocol::SampleBlock block{};
      if (protocol::DecodeExactPacket(reply, reply_size, &view) != protocol::DecodeStatus::kOk ||
          !protocol::DecodeSampleBlock(view, &block)) {
        consecutive = false;
        continue;
      }
      consecutive = consecutive && block.first_index == next_index;
      no_drops = no_drops && block.dropped_total == 0;
      next_index = block.first_index + block.sample_count;
      for (uint8_t s = 0; s < block.sample_count; ++s) {
        const int32_t field = block.samples[s].field_pt[0];
        plausible = plausible && field > 38'000'000 && field < 58'000'000;
      }
    }
  }
  MAGAV_CHECK(consecutive);
  MAGAV_CHECK(no_drops);
  MAGAV_CHECK(plausible);
  MAGAV_CHECK(next_index == 2000);
}

}  // namespace magav::apps
