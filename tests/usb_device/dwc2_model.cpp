#include "dwc2_model.h"

namespace magav::usb::testing {

using namespace dwc2;

Dwc2Model::Dwc2Model() : regs_(std::make_unique<Dwc2Registers>()) {
  regs_->GRSTCTL = kGrstctlAhbidl;
  for (size_t n = 0; n < kDwc2EndpointCount; ++n) regs_->in[n].DTXFSTS = Dwc2Controller::kTxFifoWords[n];
}

Dwc2Controller::Options Dwc2Model::Options(bool vbus_sensing) {
  Dwc2Controller::Options options;
  options.vbus_sensing = vbus_sensing;
  options.wait_hook = &Dwc2Model::Hook;
  options.wait_context = this;
  return options;
}

void Dwc2Model::Hook(void* self) { static_cast<Dwc2Model*>(self)->Progress(); }

void Dwc2Model::Progress() {
  Dwc2Registers& r = *regs_;
  r.GRSTCTL = (r.GRSTCTL & ~(kGrstctlCsrst | kGrstctlTxfflsh | kGrstctlRxfflsh)) | kGrstctlAhbidl;
  for (size_t n = 0; n < kDwc2EndpointCount; ++n) {
    if ((r.in[n].DIEPCTL & kEpctlEpdis) != 0) {
      r.in[n].DIEPCTL = r.in[n].DIEPCTL & ~(kEpctlEpdis | kEpctlEpena);
      r.in[n].DIEPINT = r.in[n].DIEPINT | kEpintEpdisd;
    }
    if ((r.out[n].DOEPCTL & kEpctlEpdis) != 0) {
      r.out[n].DOEPCTL = r.out[n].DOEPCTL & ~(kEpctlEpdis | kEpctlEpena);
      r.out[n].DOEPINT = r.out[n].DOEPINT | kEpintEpdisd;
    }
  }
  if ((r.DCTL & kDctlSgonak) != 0) r.GINTSTS = r.GINTSTS | kGintGonakeff;
}

void Dwc2Model::Interrupt(uint32_t gintsts, uint32_t daint) {
  Dwc2Registers& r = *regs_;
  r.GINTSTS = gintsts;
  r.DAINT = daint;
  controller_->HandleInterrupt();
  r.GINTSTS = 0;
  r.DAINT = 0;
  r.GRXSTSP = 0;
  r.DCTL = r.DCTL & ~(kDctlSgonak | kDctlCgonak | kDctlCginak);  // write-only bits
  for (size_t n = 0; n < kDwc2EndpointCount; ++n) {
    r.in[n].DIEPINT = 0;
    r.out[n].DOEPINT = 0;
  }
}

void Dwc2Model::PushReceiveEntry(uint8_t endpoint_number, uint32_t packet_status, const Bytes& data) {
  Dwc2Registers& r = *regs_;
  r.GRXSTSP = endpoint_number | (static_cast<uint32_t>(data.size()) << kRxstsBcntShift) |
              (packet_status << kRxstsPktstsShift);
  for (size_t w = 0; w < (data.size() + 3) / 4; ++w) {
    uint32_t word = 0;
    for (size_t b = 0; b < 4 && 4 * w + b < data.size(); ++b) word |= static_cast<uint32_t>(data[4 * w + b]) << (8 * b);
    r.fifo[0][w] = word;
  }
  Interrupt(kGintRxflvl);
}

void Dwc2Model::BusReset() {
  Interrupt(kGintUsbrst);
  regs_->DSTS = 3u << 1;  // enumerated at full speed
  Interrupt(kGintEnumdne);
}

void Dwc2Model::Setup(const Bytes& setup) {
  Dwc2Registers& r = *regs_;
  // The core clears an EP0 stall when a SETUP arrives.
  r.in[0].DIEPCTL = r.in[0].DIEPCTL & ~kEpctlStall;
  r.out[0].DOEPCTL = r.out[0].DOEPCTL & ~kEpctlStall;
  PushReceiveEntry(0, kPktstsSetupData, setup);
  PushReceiveEntry(0, kPktstsSetupDone, {});
  r.out[0].DOEPINT = kEpintStup;
  Interrupt(kGintOepint, DaintOut(0));
}

std::optional<Bytes> Dwc2Model::TakeIn(uint8_t endpoint_address) {
  Dwc2Registers& r = *regs_;
  const size_t n = endpoint_address & 0x0F;
  Dwc2InEndpoint& ep = r.in[n];
  if ((ep.DIEPCTL & kEpctlStall) != 0 || (ep.DIEPCTL & kEpctlEpena) == 0) return std::nullopt;
  const size_t size = ep.DIEPTSIZ & kTsizXfrsizMask;
  Bytes packet;
  for (size_t w = 0; w < (size + 3) / 4; ++w) {
    const uint32_t word = r.fifo[n][w];
    r.fifo[n][w] = 0;
    for (size_t b = 0; b < 4 && 4 * w + b < size; ++b) packet.push_back(static_cast<uint8_t>(word >> (8 * b)));
  }
  ep.DIEPCTL = ep.DIEPCTL & ~kEpctlEpena;
  ep.DIEPTSIZ = 0;
  ep.DIEPINT = kEpintXfrc;
  Interrupt(kGintIepint, DaintIn(n));
  return packet;
}

bool Dwc2Model::SendOut(uint8_t endpoint_address, const Bytes& data) {
  Dwc2Registers& r = *regs_;
  const auto n = static_cast<uint8_t>(endpoint_address & 0x0F);
  Dwc2OutEndpoint& ep = r.out[n];
  if ((ep.DOEPCTL & kEpctlStall) != 0 || (ep.DOEPCTL & kEpctlEpena) == 0) return false;
  const size_t max = n == 0 ? 64 : (ep.DOEPCTL & kEpctlMpsizMask);
  if (data.size() > max || data.size() > (ep.DOEPTSIZ & kTsizXfrsizMask)) return false;  // babble
  PushReceiveEntry(n, kPktstsOutData, data);
  PushReceiveEntry(n, kPktstsOutDone, {});
  ep.DOEPCTL = ep.DOEPCTL & ~kEpctlEpena;
  ep.DOEPINT = kEpintXfrc;
  Interrupt(kGintOepint, DaintOut(n));
  return true;
}

bool Dwc2Model::Stalled(uint8_t endpoint_address) const {
  const size_t n = endpoint_address & 0x0F;
  if ((endpoint_address & 0x80) != 0) return (regs_->in[n].DIEPCTL & kEpctlStall) != 0;
  return (regs_->out[n].DOEPCTL & kEpctlStall) != 0;
}

}  // namespace magav::usb::testing
