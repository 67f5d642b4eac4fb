#include "magav/usb/usb_control.h"

namespace magav::usb {

void UsbControl::Reset() {
  stage_ = Stage::kIdle;
  in_data_ = nullptr;
  in_remaining_ = 0;
  in_zero_length_packet_due_ = false;
  out_received_ = 0;
}

void UsbControl::StallBoth() {
  controller_.Stall(kEp0In);
  controller_.Stall(kEp0Out);
  stage_ = Stage::kStalled;
}

void UsbControl::StartStatusIn() {
  stage_ = Stage::kStatusIn;
  controller_.StartIn(kEp0In, nullptr, 0);
}

void UsbControl::OnSetup(const uint8_t bytes[SetupPacket::kSize]) {
  Reset();  // a SETUP aborts the transfer in progress (USB 2.0 section 8.5.3)
  setup_ = SetupPacket::Parse(bytes);
  const ControlReply reply = handler_.OnControlRequest(setup_);
  switch (reply.kind) {
    case ControlReply::Kind::kStall:
      StallBoth();
      return;
    case ControlReply::Kind::kAcknowledge:
      // A request without a data stage must say so (wLength 0); otherwise the host expects data.
      if (setup_.length != 0) return StallBoth();
      return StartStatusIn();
    case ControlReply::Kind::kDataIn: {
      if (!setup_.device_to_host()) return StallBoth();
      if (setup_.length == 0) return StartStatusIn();
      const size_t size = reply.size < setup_.length ? reply.size : setup_.length;
      in_data_ = reply.data;
      in_remaining_ = size;
      // A short transfer that ends on a packet boundary needs a zero-length packet to end it.
      in_zero_length_packet_due_ = size < setup_.length && size % kEp0MaxPacketSize == 0;
      stage_ = Stage::kDataIn;
      return SendNextInPacket();
    }
    case ControlReply::Kind::kDataOut:
      if (setup_.device_to_host() || setup_.length == 0 || setup_.length > kMaxOutDataSize) return StallBoth();
      stage_ = Stage::kDataOut;
      controller_.ArmOut(kEp0Out);
      return;
  }
}

void UsbControl::SendNextInPacket() {
  if (in_remaining_ > 0) {
    const size_t chunk = in_remaining_ < kEp0MaxPacketSize ? in_remaining_ : kEp0MaxPacketSize;
    controller_.StartIn(kEp0In, in_data_, chunk);
    in_data_ += chunk;
    in_remaining_ -= chunk;
    return;
  }
  if (in_zero_length_packet_due_) {
    in_zero_length_packet_due_ = false;
    controller_.StartIn(kEp0In, nullptr, 0);
    return;
  }
  // Data stage sent: the host ends the transfer with a zero-length OUT packet.
  stage_ = Stage::kStatusOut;
  controller_.ArmOut(kEp0Out);
}

void UsbControl::OnInComplete() {
  switch (stage_) {
    case Stage::kDataIn:
      SendNextInPacket();
      return;
    case Stage::kStatusIn:
      stage_ = Stage::kIdle;
      handler_.OnControlStatusDone(setup_);
      return;
    default:
      return;  // a packet of an aborted transfer
  }
}

void UsbControl::OnOutReceived(const uint8_t* data, size_t size) {
  switch (stage_) {
    case Stage::kDataOut: {
      const size_t room = setup_.length - out_received_;
      const size_t take = size < room ? size : room;
      for (size_t i = 0; i < take; ++i) out_data_[out_received_ + i] = data[i];
      out_received_ += take;
      if (out_received_ < setup_.length && size == kEp0MaxPacketSize) {
        controller_.ArmOut(kEp0Out);  // more to come
        return;
      }
      // All of wLength, or a short packet that ends the data stage early.
      if (handler_.OnControlOutData(setup_, out_data_, out_received_)) return StartStatusIn();
      return StallBoth();
    }
    case Stage::kStatusOut:
    case Stage::kDataIn:  // the host may end an IN data stage early with the status packet
      stage_ = Stage::kIdle;
      handler_.OnControlStatusDone(setup_);
      return;
    default:
      return;
  }
}

}  // namespace magav::usb
