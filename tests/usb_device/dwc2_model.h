// A register-level model of the OTG FS (DWC2) core for the driver tests: the register block is plain RAM
// (a Dwc2Registers), and the model plays the hardware's part between the driver's accesses. It pushes
// receive-FIFO entries (the GRXSTSP word and the packet's data words in FIFO window 0), raises interrupt bits
// and calls HandleInterrupt(), takes the packets the driver wrote into the IN FIFOs when the host sends an IN
// token, and, through the driver's wait hook, completes what the hardware completes by itself (soft reset,
// FIFO flushes, endpoint disables, global OUT NAK).
//
// Simplifications: a write-1-to-clear register reads back what the driver wrote until the next interrupt,
// when the model clears it; write-only bits (CNAK, SNAK, SD0PID, ...) stay visible in the RAM, which the
// tests use to see that they were written.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "magav/usb/dwc2_controller.h"
#include "usb_host.h"

namespace magav::usb::testing {

class Dwc2Model final : public UsbHostBus {
 public:
  Dwc2Model();

  Dwc2Registers& regs() { return *regs_; }
  // Driver options whose wait hook runs the model's hardware progress.
  Dwc2Controller::Options Options(bool vbus_sensing = false);
  void Attach(Dwc2Controller& controller) { controller_ = &controller; }
  // After Init: the driver wrote all ones to GINTSTS to clear it; the hardware would read 0 (device mode).
  void AfterInit() { regs_->GINTSTS = 0; }

  // Raises interrupt bits, lets the driver handle them, then clears them as the driver's writes would have.
  void Interrupt(uint32_t gintsts, uint32_t daint = 0);
  // One receive-FIFO entry (status word + data), signalled with RXFLVL.
  void PushReceiveEntry(uint8_t endpoint_number, uint32_t packet_status, const Bytes& data);

  // UsbHostBus
  void BusReset() override;
  void Setup(const Bytes& setup) override;
  std::optional<Bytes> TakeIn(uint8_t endpoint_address) override;
  bool SendOut(uint8_t endpoint_address, const Bytes& data) override;
  bool Stalled(uint8_t endpoint_address) const override;
  void StartOfFrame() override { Interrupt(dwc2::kGintSof); }

 private:
  static void Hook(void* self);
  void Progress();

  std::unique_ptr<Dwc2Registers> regs_;
  Dwc2Controller* controller_ = nullptr;
};

}  // namespace magav::usb::testing
