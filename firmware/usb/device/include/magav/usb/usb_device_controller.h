// The port interface between the device core (UsbDevice) and a USB device controller (a "DCD" in TinyUSB's
// words): everything a backend must provide, and the events it reports back. Dwc2Controller implements it for
// the STM32 OTG FS core; the tests implement it with a fake that records the calls.
//
// Rules every backend follows:
//  - No heap, no exceptions, bounded work in every call (a wait on a hardware bit has an iteration cap).
//  - EP0 is the controller's own: it is ready at 64 bytes after each bus reset, receives every SETUP packet
//    (even while stalled: a SETUP clears an EP0 stall, USB 2.0 section 8.5.3.4), and is never opened/closed.
//  - Endpoints are named by their USB address (0x81 = IN 1, 0x01 = OUT 1). IN and OUT transfers are one
//    packet (at most the endpoint's max packet size) each; the core chains packets itself.
//  - Events are delivered from the controller's interrupt handler (or whatever context the board calls it
//    from); the core never calls back into the controller from a different context than the events.
#pragma once

#include <cstddef>
#include <cstdint>

#include "magav/hal/status.h"
#include "magav/usb/usb_standard.h"

namespace magav::usb {

// What the controller reports to the core. Data pointers are valid during the call only.
class UsbControllerEvents {
 public:
  // The host reset the bus: the address is 0, every non-control endpoint is closed, EP0 is ready at 64 bytes.
  virtual void OnBusReset() = 0;
  // A SETUP packet (8 bytes) arrived on EP0. It aborts any control transfer in progress.
  virtual void OnSetup(const uint8_t setup[SetupPacket::kSize]) = 0;
  // One OUT packet (size 0..max packet) arrived on an armed OUT endpoint; the endpoint is not armed any more.
  virtual void OnOutReceived(uint8_t endpoint_address, const uint8_t* data, size_t size) = 0;
  // The packet started with StartIn() on this IN endpoint was sent and acknowledged.
  virtual void OnInComplete(uint8_t endpoint_address) = 0;
  // Start of frame (every 1 ms while the bus is active): lets the core restart idle endpoints.
  virtual void OnStartOfFrame() = 0;
  virtual void OnSuspend() = 0;
  virtual void OnResume() = 0;

 protected:
  ~UsbControllerEvents() = default;
};

// Public non-virtual methods over private virtual Do*() (the backend's part).
class UsbDeviceController {
 public:
  // Brings the controller up (device mode, full speed, FIFOs, interrupts), disconnected from the bus.
  // kFailedPrecondition when the hardware does not respond (e.g. its clock is off).
  hal::Status Init(UsbControllerEvents& events) { return DoInit(events); }
  // Shows the device to the host (D+ pull-up on) / hides it.
  void Connect() { DoConnect(); }
  void Disconnect() { DoDisconnect(); }

  // Sets the device address (0..127). When SetsAddressBeforeStatus() is true, the core calls it on receipt of
  // SET_ADDRESS, before the status stage (DWC2 needs that); otherwise after the status stage has completed.
  void SetAddress(uint8_t address) { DoSetAddress(address); }
  bool SetsAddressBeforeStatus() const { return DoSetsAddressBeforeStatus(); }

  // Opens a non-control endpoint (configuration set): data toggle DATA0, not stalled, not armed.
  // kInvalidArgument when the controller has no such endpoint or size.
  hal::Status OpenEndpoint(uint8_t address, EndpointType type, uint16_t max_packet_size) {
    return DoOpenEndpoint(address, type, max_packet_size);
  }
  // Closes it (configuration 0): a packet in flight is dropped.
  void CloseEndpoint(uint8_t address) { DoCloseEndpoint(address); }

  // Stalls an endpoint (every token is answered with STALL); for EP0 both directions, until the next SETUP.
  // A packet in flight on a stalled IN endpoint is dropped (no OnInComplete).
  void Stall(uint8_t address) { DoStall(address); }
  // Ends the stall and resets the data toggle to DATA0 (CLEAR_FEATURE(ENDPOINT_HALT)); an armed OUT endpoint
  // stays armed.
  void Unstall(uint8_t address) { DoUnstall(address); }

  // Sends one packet (0..max packet size bytes; 0 is a zero-length packet) on an IN endpoint. The controller
  // copies the data before returning. OnInComplete() follows when the host has taken it. kInvalidArgument:
  // too long or not open; kResourceExhausted: the previous packet is still in flight.
  hal::Status StartIn(uint8_t address, const uint8_t* data, size_t size) { return DoStartIn(address, data, size); }
  // Lets an OUT endpoint accept one packet (until then the host is NAKed); OnOutReceived() follows.
  hal::Status ArmOut(uint8_t address) { return DoArmOut(address); }

 protected:
  ~UsbDeviceController() = default;

 private:
  virtual hal::Status DoInit(UsbControllerEvents& events) = 0;
  virtual void DoConnect() = 0;
  virtual void DoDisconnect() = 0;
  virtual void DoSetAddress(uint8_t address) = 0;
  virtual bool DoSetsAddressBeforeStatus() const = 0;
  virtual hal::Status DoOpenEndpoint(uint8_t address, EndpointType type, uint16_t max_packet_size) = 0;
  virtual void DoCloseEndpoint(uint8_t address) = 0;
  virtual void DoStall(uint8_t address) = 0;
  virtual void DoUnstall(uint8_t address) = 0;
  virtual hal::Status DoStartIn(uint8_t address, const uint8_t* data, size_t size) = 0;
  virtual hal::Status DoArmOut(uint8_t address) = 0;
};

}  // namespace magav::usb
