// The device core (UsbDevice) on the fake controller: enumeration as Linux and Windows perform it, the
// chapter-9 and HID requests, halts, and packets both ways through hal::HostLink.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "fake_controller.h"
#include "magav/usb/usb_device.h"

namespace magav::usb {
namespace {

using hal::Status;
using testing::Bytes;
using testing::ControlRead;
using testing::ControlResult;
using testing::ControlWrite;
using testing::FakeController;
using testing::SetupBytes;

constexpr uint8_t kHidIn = 0x81, kHidOut = 0x01, kBulkIn = 0x82, kBulkOut = 0x02;

UsbDeviceIdentity TestIdentity() {
  UsbDeviceIdentity identity{};
  const uint8_t unique_id[12] = {0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0xF0, 0x01, 0x23, 0x45, 0x67};
  FormatSerialNumber(unique_id, identity.serial_number);
  return identity;
}

std::string AsciiFromStringDescriptor(const Bytes& d) {
  std::string s;
  for (size_t i = 2; i + 1 < d.size(); i += 2) s.push_back(static_cast<char>(d[i]));
  return s;
}

Bytes Packet(size_t size, uint8_t first) {
  Bytes p(size);
  std::iota(p.begin(), p.end(), first);
  return p;
}

class UsbDeviceTest : public ::testing::Test {
 protected:
  UsbDeviceTest() { EXPECT_EQ(device_.Start(), Status::kOk); }

  ControlResult GetDescriptor(uint8_t type, uint8_t index, uint16_t length, uint16_t language = 0) {
    return ControlRead(controller_, SetupBytes(0x80, 6, static_cast<uint16_t>(type << 8 | index), language, length));
  }
  ControlResult Write(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index) {
    return ControlWrite(controller_, SetupBytes(request_type, request, value, index, 0));
  }
  ControlResult Read(uint8_t request_type, uint8_t request, uint16_t value, uint16_t index, uint16_t length) {
    return ControlRead(controller_, SetupBytes(request_type, request, value, index, length));
  }

  void Enumerate() {
    controller_.BusReset();
    ASSERT_TRUE(Write(0x00, 5, 3, 0).ok());
    ASSERT_TRUE(Write(0x00, 9, 1, 0).ok());
    ASSERT_TRUE(device_.configured());
  }

  Status Send(const Bytes& p) { return device_.host_link().Send(p.data(), p.size()); }
  Status Receive(Bytes* p) {
    uint8_t buffer[64];
    size_t size = 0;
    const Status s = device_.host_link().Receive(buffer, sizeof buffer, &size);
    p->assign(buffer, buffer + (s == Status::kOk ? size : 0));
    return s;
  }

  FakeController controller_;
  UsbDevice device_{controller_, TestIdentity()};
};

TEST_F(UsbDeviceTest, StartInitialisesAndConnects) {
  ASSERT_GE(controller_.calls.size(), 2u);
  EXPECT_EQ(controller_.calls[0].what, "init");
  EXPECT_EQ(controller_.calls[1].what, "connect");
  EXPECT_TRUE(controller_.connected);
  EXPECT_FALSE(device_.configured());
}

TEST(UsbDeviceStart, ControllerFailureIsReportedAndNotConnected) {
  FakeController controller;
  controller.init_status = Status::kFailedPrecondition;
  UsbDevice device(controller, TestIdentity());
  EXPECT_EQ(device.Start(), Status::kFailedPrecondition);
  EXPECT_FALSE(controller.connected);
}

TEST_F(UsbDeviceTest, EnumeratesAsLinuxDoes) {
  // Linux (hub_port_init): 64-byte device descriptor read at address 0, a second reset, SET_ADDRESS, then
  // the 18-byte device descriptor, the 9-byte configuration header, the whole configuration, the strings.
  controller_.BusReset();
  auto device = GetDescriptor(1, 0, 64);
  ASSERT_TRUE(device.ok()) << device.error;
  EXPECT_EQ(device.data, Bytes(kDeviceDescriptor.begin(), kDeviceDescriptor.end()));
  EXPECT_EQ(device.packet_sizes, (std::vector<size_t>{18}));
  controller_.BusReset();

  controller_.ClearCalls();
  ASSERT_TRUE(Write(0x00, 5, 42, 0).ok());
  // DWC2 style: the address is set before the status stage, i.e. before the zero-length IN packet.
  ASSERT_GE(controller_.calls.size(), 2u);
  EXPECT_EQ(controller_.calls[0].what, "address");
  EXPECT_EQ(controller_.calls[0].value, 42u);
  EXPECT_EQ(controller_.calls[1].what, "in");
  EXPECT_EQ(controller_.calls[1].value, 0u);
  EXPECT_EQ(controller_.address, 42);
  EXPECT_EQ(device_.address(), 42);

  device = GetDescriptor(1, 0, 18);
  ASSERT_TRUE(device.ok());
  EXPECT_EQ(device.data.size(), 18u);
  EXPECT_EQ(device.data[8] | device.data[9] << 8, 0x1209);   // idVendor
  EXPECT_EQ(device.data[10] | device.data[11] << 8, 0x0006);  // idProduct

  const auto header = GetDescriptor(2, 0, 9);
  ASSERT_TRUE(header.ok());
  ASSERT_EQ(header.data.size(), 9u);
  const uint16_t total = static_cast<uint16_t>(header.data[2] | header.data[3] << 8);
  EXPECT_EQ(total, 64);
  const auto config = GetDescriptor(2, 0, total);
  ASSERT_TRUE(config.ok());
  EXPECT_EQ(config.data.size(), 64u);
  EXPECT_EQ(config.packet_sizes, (std::vector<size_t>{64}));  // exactly wLength: no zero-length packet

  const auto languages = GetDescriptor(3, 0, 255);
  ASSERT_TRUE(languages.ok());
  EXPECT_EQ(languages.data, (Bytes{4, 3, 0x09, 0x04}));
  EXPECT_EQ(AsciiFromStringDescriptor(GetDescriptor(3, 1, 255, 0x0409).data), "magav project");
  EXPECT_EQ(AsciiFromStringDescriptor(GetDescriptor(3, 2, 255, 0x0409).data), "magav induction magnetometer");
  EXPECT_EQ(AsciiFromStringDescriptor(GetDescriptor(3, 3, 255, 0x0409).data), "123456789ABCDEF001234567");

  controller_.ClearCalls();
  ASSERT_TRUE(Write(0x00, 9, 1, 0).ok());  // SET_CONFIGURATION 1
  EXPECT_TRUE(device_.configured());
  ASSERT_EQ(controller_.open_endpoints.size(), 4u);
  EXPECT_EQ(controller_.open_endpoints.at(kHidIn), EndpointType::kInterrupt);
  EXPECT_EQ(controller_.open_endpoints.at(kHidOut), EndpointType::kInterrupt);
  EXPECT_EQ(controller_.open_endpoints.at(kBulkIn), EndpointType::kBulk);
  EXPECT_EQ(controller_.open_endpoints.at(kBulkOut), EndpointType::kBulk);
  EXPECT_TRUE(controller_.armed_out.count(kHidOut));
  EXPECT_TRUE(controller_.armed_out.count(kBulkOut));
  EXPECT_EQ(Read(0x80, 8, 0, 0, 1).data, Bytes{1});  // GET_CONFIGURATION

  // usbhid: the report descriptor through the interface, then SET_IDLE(0).
  const auto report = Read(0x81, 6, 0x2200, 0, 25);
  ASSERT_TRUE(report.ok());
  EXPECT_EQ(report.data, Bytes(kHidReportDescriptor.begin(), kHidReportDescriptor.end()));
  EXPECT_TRUE(Write(0x21, 0x0A, 0, 0).ok());
}

TEST_F(UsbDeviceTest, EnumeratesAsWindowsDoes) {
  controller_.BusReset();
  ASSERT_TRUE(GetDescriptor(1, 0, 64).ok());
  controller_.BusReset();
  ASSERT_TRUE(Write(0x00, 5, 9, 0).ok());
  ASSERT_TRUE(GetDescriptor(1, 0, 18).ok());
  // Windows asks for 255 bytes of configuration: 64 bytes, ending on a packet boundary -> zero-length packet.
  const auto config = GetDescriptor(2, 0, 255);
  ASSERT_TRUE(config.ok()) << config.error;
  EXPECT_EQ(config.data.size(), 64u);
  EXPECT_EQ(config.packet_sizes, (std::vector<size_t>{64, 0}));
  // bcdUSB 2.1: the BOS header, then the whole BOS.
  const auto bos_header = GetDescriptor(0x0F, 0, 5);
  ASSERT_TRUE(bos_header.ok());
  ASSERT_EQ(bos_header.data.size(), 5u);
  const uint16_t bos_total = static_cast<uint16_t>(bos_header.data[2] | bos_header.data[3] << 8);
  EXPECT_EQ(bos_total, 33);
  const auto bos = GetDescriptor(0x0F, 0, bos_total);
  ASSERT_TRUE(bos.ok());
  ASSERT_EQ(bos.data.size(), 33u);
  // The platform capability names the vendor code and the set's length: fetch the set with them.
  const uint8_t vendor_code = bos.data[31];
  const uint16_t set_length = static_cast<uint16_t>(bos.data[29] | bos.data[30] << 8);
  EXPECT_EQ(set_length, 178);
  const auto set = Read(0xC0, vendor_code, 0, 7, set_length);
  ASSERT_TRUE(set.ok()) << set.error;
  EXPECT_EQ(set.data, Bytes(kMsOs20DescriptorSet.begin(), kMsOs20DescriptorSet.end()));
  EXPECT_EQ(set.packet_sizes, (std::vector<size_t>{64, 64, 50}));
  // A full-speed-only device has no device qualifier; no MS OS 1.0 string either.
  EXPECT_TRUE(GetDescriptor(6, 0, 10).stalled);
  EXPECT_TRUE(GetDescriptor(3, 0xEE, 18).stalled);
  ASSERT_TRUE(Write(0x00, 9, 1, 0).ok());
  EXPECT_TRUE(device_.configured());
}

TEST(UsbDeviceAddress, AppliedAfterTheStatusStageWhenTheControllerWantsIt) {
  FakeController controller;
  controller.address_before_status = false;
  UsbDevice device(controller, TestIdentity());
  ASSERT_EQ(device.Start(), Status::kOk);
  controller.BusReset();
  controller.Setup(SetupBytes(0x00, 5, 17, 0, 0));
  EXPECT_EQ(controller.Count("address", 0), 0u);  // status stage pending
  ASSERT_TRUE(controller.TakeIn(0x80).has_value());
  EXPECT_EQ(controller.Count("address", 0), 1u);
  EXPECT_EQ(controller.address, 17);
}

TEST_F(UsbDeviceTest, UnsupportedRequestsStallAndTheNextRequestWorks) {
  controller_.BusReset();
  EXPECT_TRUE(Read(0x80, 0x42, 0, 0, 4).stalled);                 // unknown standard request
  EXPECT_TRUE(GetDescriptor(0x42, 0, 10).stalled);                // unknown descriptor type
  EXPECT_TRUE(GetDescriptor(2, 1, 9).stalled);                    // configuration index 1
  EXPECT_TRUE(GetDescriptor(3, 4, 255).stalled);                  // string index 4
  EXPECT_TRUE(Read(0xC0, kMsVendorCode, 0, 4, 16).stalled);      // MS OS 1.0 index 4
  EXPECT_TRUE(Read(0xC0, 0x55, 0, 7, 16).stalled);               // another vendor code
  EXPECT_TRUE(Write(0x00, 3, kFeatureDeviceRemoteWakeup, 0).stalled);  // no remote wakeup
  EXPECT_TRUE(Write(0x00, 3, kFeatureTestMode, 0x0100).stalled);
  EXPECT_TRUE(Write(0x00, 9, 2, 0).stalled);                      // configuration 2
  EXPECT_TRUE(Write(0x00, 5, 128, 0).stalled);                    // address out of range
  EXPECT_TRUE(ControlRead(controller_, SetupBytes(0x80, 5, 3, 0, 0)).stalled);  // SET_ADDRESS as a read
  EXPECT_EQ(device_.address(), 0);
  EXPECT_TRUE(Read(0x82, 0, 0, 0x82, 2).stalled);  // GET_STATUS of an endpoint before configuration
  EXPECT_TRUE(Read(0xA1, 0x03, 0, 0, 1).stalled);  // HID request before configuration
  EXPECT_TRUE(Read(0x81, 10, 0, 0, 1).stalled);    // GET_INTERFACE before configuration
  EXPECT_TRUE(GetDescriptor(1, 0, 18).ok());
  EXPECT_EQ(Read(0x80, 0, 0, 0, 2).data, (Bytes{0, 0}));  // GET_STATUS device: bus powered, no wakeup
}

TEST_F(UsbDeviceTest, StatusConfigurationAndInterfaceRequests) {
  Enumerate();
  EXPECT_EQ(Read(0x81, 0, 0, 1, 2).data, (Bytes{0, 0}));  // GET_STATUS interface 1
  EXPECT_TRUE(Read(0x81, 0, 0, 2, 2).stalled);            // no interface 2
  EXPECT_EQ(Read(0x81, 10, 0, 0, 1).data, Bytes{0});      // GET_INTERFACE 0
  EXPECT_TRUE(Write(0x01, 11, 0, 1).ok());                // SET_INTERFACE 1 alt 0
  EXPECT_TRUE(Write(0x01, 11, 1, 1).stalled);             // no alternate setting 1
  EXPECT_TRUE(Write(0x00, 9, 0, 0).ok());                 // SET_CONFIGURATION 0
  EXPECT_FALSE(device_.configured());
  EXPECT_TRUE(controller_.open_endpoints.empty());
  EXPECT_EQ(Read(0x80, 8, 0, 0, 1).data, Bytes{0});
  EXPECT_EQ(Send(Bytes{1, 2, 3}), Status::kFailedPrecondition);
}

TEST_F(UsbDeviceTest, HidClassRequests) {
  Enumerate();
  const auto hid = Read(0x81, 6, 0x2100, 0, 9);  // HID class descriptor
  ASSERT_TRUE(hid.ok());
  EXPECT_EQ(hid.data, (Bytes{0x09, 0x21, 0x11, 0x01, 0x00, 0x01, 0x22, 25, 0x00}));
  EXPECT_TRUE(Read(0x81, 6, 0x2200, 1, 25).stalled);  // interface 1 is no HID interface
  EXPECT_TRUE(Write(0x21, 0x0A, 0x0100, 0).ok());     // SET_IDLE 4 ms
  EXPECT_EQ(Read(0xA1, 0x02, 0, 0, 1).data, Bytes{1});  // GET_IDLE
  EXPECT_EQ(Read(0xA1, 0x03, 0, 0, 1).data, Bytes{1});  // GET_PROTOCOL: report
  EXPECT_TRUE(Write(0x21, 0x0B, 1, 0).ok());            // SET_PROTOCOL report
  EXPECT_TRUE(Write(0x21, 0x0B, 0, 0).stalled);         // boot protocol: not supported
  EXPECT_EQ(Read(0xA1, 0x01, 0x0100, 0, 64).data, Bytes(64, 0));  // GET_REPORT input
  EXPECT_TRUE(Read(0xA1, 0x01, 0x0300, 0, 64).stalled);           // feature report: none
  EXPECT_TRUE(Read(0xA1, 0x03, 0, 1, 1).stalled);                 // class request to interface 1
}

TEST_F(UsbDeviceTest, HaltAndClearHaltOnBulkEndpoints) {
  Enumerate();
  ASSERT_TRUE(Write(0x02, 3, kFeatureEndpointHalt, kBulkIn).ok());  // SET_FEATURE(ENDPOINT_HALT) 0x82
  EXPECT_TRUE(controller_.Stalled(kBulkIn));
  EXPECT_TRUE(device_.endpoint_halted(kBulkIn));
  EXPECT_EQ(Read(0x82, 0, 0, kBulkIn, 2).data, (Bytes{1, 0}));
  // Packets wait while the endpoint is halted.
  ASSERT_EQ(Send(Bytes{1, 2, 3}), Status::kOk);
  controller_.StartOfFrame();
  EXPECT_FALSE(controller_.pending_in.count(kBulkIn));
  // CLEAR_FEATURE: stall off, data toggle reset (Unstall), the packet goes out.
  controller_.ClearCalls();
  ASSERT_TRUE(Write(0x02, 1, kFeatureEndpointHalt, kBulkIn).ok());
  EXPECT_EQ(controller_.Count("unstall", kBulkIn), 1u);
  EXPECT_FALSE(controller_.Stalled(kBulkIn));
  EXPECT_EQ(Read(0x82, 0, 0, kBulkIn, 2).data, (Bytes{0, 0}));
  EXPECT_EQ(controller_.TakeIn(kBulkIn), (Bytes{1, 2, 3}));

  // Bulk OUT: halted, the host's packet is refused; cleared, it is taken again.
  ASSERT_TRUE(Write(0x02, 3, kFeatureEndpointHalt, kBulkOut).ok());
  EXPECT_FALSE(controller_.SendOut(kBulkOut, Bytes{9, 9}));
  EXPECT_EQ(Read(0x82, 0, 0, kBulkOut, 2).data, (Bytes{1, 0}));
  ASSERT_TRUE(Write(0x02, 1, kFeatureEndpointHalt, kBulkOut).ok());
  EXPECT_TRUE(controller_.SendOut(kBulkOut, Bytes{7, 7}));
  Bytes received;
  EXPECT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, (Bytes{7, 7}));

  // CLEAR_FEATURE on an endpoint that is not halted still resets the toggle; unknown endpoints stall.
  controller_.ClearCalls();
  EXPECT_TRUE(Write(0x02, 1, kFeatureEndpointHalt, kHidIn).ok());
  EXPECT_EQ(controller_.Count("unstall", kHidIn), 1u);
  EXPECT_TRUE(Write(0x02, 3, kFeatureEndpointHalt, 0x83).stalled);
  EXPECT_TRUE(Read(0x82, 0, 0, 0x03, 2).stalled);
}

TEST_F(UsbDeviceTest, PacketsGoOutOnBulkUntilTheHostSpeaksHid) {
  Enumerate();
  // Before the host sent anything: bulk, at the packet's own size.
  ASSERT_EQ(Send(Packet(12, 1)), Status::kOk);
  EXPECT_FALSE(controller_.pending_in.count(kBulkIn));  // waits for the next frame
  controller_.StartOfFrame();
  EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(12, 1));

  // The host sends on bulk: the packet reaches Receive() as it was; the reply goes to bulk.
  ASSERT_TRUE(controller_.SendOut(kBulkOut, Packet(8, 50)));
  Bytes received;
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, Packet(8, 50));
  ASSERT_EQ(Send(Packet(20, 3)), Status::kOk);
  controller_.StartOfFrame();
  EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(20, 3));
  EXPECT_EQ(Receive(&received), Status::kUnavailable);

  // The host sends a 64-byte HID report: Receive() returns the report; the reply is a padded HID report.
  Bytes report = Packet(8, 70);
  report.resize(64, 0);
  ASSERT_TRUE(controller_.SendOut(kHidOut, report));
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, report);
  ASSERT_EQ(Send(Packet(10, 5)), Status::kOk);
  controller_.StartOfFrame();
  Bytes padded = Packet(10, 5);
  padded.resize(64, 0);
  EXPECT_EQ(controller_.TakeIn(kHidIn), padded);
  EXPECT_FALSE(controller_.pending_in.count(kBulkIn));

  // An output report through SET_REPORT counts as HID too.
  ASSERT_TRUE(controller_.SendOut(kBulkOut, Packet(8, 1)));  // back to bulk first
  ASSERT_EQ(Receive(&received), Status::kOk);
  ASSERT_TRUE(ControlWrite(controller_, SetupBytes(0x21, 0x09, 0x0200, 0, 64), report).ok());
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, report);
  ASSERT_EQ(Send(Packet(4, 9)), Status::kOk);
  controller_.StartOfFrame();
  EXPECT_TRUE(controller_.pending_in.count(kHidIn));
}

TEST_F(UsbDeviceTest, PacketsLeaveInOrderOnePerCompletion) {
  Enumerate();
  for (uint8_t i = 0; i < 5; ++i) ASSERT_EQ(Send(Packet(9, static_cast<uint8_t>(10 * i))), Status::kOk);
  controller_.StartOfFrame();
  for (uint8_t i = 0; i < 5; ++i) {
    // Each completion starts the next packet at once, without waiting for a frame.
    EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(9, static_cast<uint8_t>(10 * i))) << int{i};
  }
  EXPECT_FALSE(controller_.TakeIn(kBulkIn).has_value());
}

TEST_F(UsbDeviceTest, SendRefusesWhatTheLinkCannotCarry) {
  EXPECT_EQ(Send(Packet(8, 0)), Status::kFailedPrecondition);  // not configured
  Enumerate();
  EXPECT_EQ(Send(Bytes{}), Status::kInvalidArgument);
  EXPECT_EQ(Send(Packet(65, 0)), Status::kInvalidArgument);
  EXPECT_EQ(Send(Packet(64, 0)), Status::kOk);
}

TEST_F(UsbDeviceTest, FullInQueueIsResourceExhaustedUntilTheHostReads) {
  Enumerate();
  for (size_t i = 0; i < UsbDevice::kInQueueCapacity; ++i) {
    ASSERT_EQ(Send(Packet(8, static_cast<uint8_t>(i))), Status::kOk) << i;
  }
  EXPECT_EQ(Send(Packet(8, 200)), Status::kResourceExhausted);
  controller_.StartOfFrame();                   // the first goes into the endpoint...
  EXPECT_EQ(Send(Packet(8, 100)), Status::kOk);  // ...which frees its slot
  EXPECT_EQ(Send(Packet(8, 200)), Status::kResourceExhausted);
  for (size_t i = 0; i < UsbDevice::kInQueueCapacity; ++i) {
    EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(8, static_cast<uint8_t>(i))) << i;
  }
  EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(8, 100));
}

TEST_F(UsbDeviceTest, FullOutQueueNaksTheHostInsteadOfDropping) {
  Enumerate();
  // 8 slots; the armed HID OUT endpoint holds one in reserve, so bulk takes 7 before it is NAKed.
  size_t accepted = 0;
  for (uint8_t i = 0; i < 10; ++i) {
    if (!controller_.SendOut(kBulkOut, Packet(8, static_cast<uint8_t>(i)))) break;
    ++accepted;
  }
  EXPECT_EQ(accepted, UsbDevice::kOutQueueCapacity - 1);
  Bytes report(64, 0xAB);
  EXPECT_TRUE(controller_.SendOut(kHidOut, report));  // its reserved slot
  EXPECT_FALSE(controller_.SendOut(kHidOut, report));  // now NAKed too
  Bytes received;
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, Packet(8, 0));
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, Packet(8, 1));
  EXPECT_FALSE(controller_.SendOut(kBulkOut, Packet(8, 7)));  // re-armed only at the next frame
  controller_.StartOfFrame();  // two free slots: HID OUT and bulk OUT armed again
  EXPECT_TRUE(controller_.armed_out.count(kHidOut));
  EXPECT_TRUE(controller_.SendOut(kBulkOut, Packet(8, 7)));
  for (uint8_t i = 2; i < 7; ++i) {
    ASSERT_EQ(Receive(&received), Status::kOk);
    EXPECT_EQ(received, Packet(8, i));
  }
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, report);
  ASSERT_EQ(Receive(&received), Status::kOk);
  EXPECT_EQ(received, Packet(8, 7));
  EXPECT_EQ(Receive(&received), Status::kUnavailable);
}

TEST_F(UsbDeviceTest, ReceiveIntoATooSmallBufferDropsThePacket) {
  Enumerate();
  ASSERT_TRUE(controller_.SendOut(kBulkOut, Packet(20, 0)));
  ASSERT_TRUE(controller_.SendOut(kBulkOut, Packet(8, 0)));
  uint8_t small[10];
  size_t size = 0;
  EXPECT_EQ(device_.host_link().Receive(small, sizeof small, &size), Status::kResourceExhausted);
  EXPECT_EQ(device_.host_link().Receive(small, sizeof small, &size), Status::kOk);
  EXPECT_EQ(size, 8u);
}

TEST_F(UsbDeviceTest, ZeroLengthBulkPacketIsNoPacket) {
  Enumerate();
  ASSERT_TRUE(controller_.SendOut(kBulkOut, Bytes{}));
  Bytes received;
  EXPECT_EQ(Receive(&received), Status::kUnavailable);
  EXPECT_TRUE(controller_.armed_out.count(kBulkOut));
}

TEST_F(UsbDeviceTest, BusResetFlushesBothQueues) {
  Enumerate();
  ASSERT_TRUE(controller_.SendOut(kHidOut, Bytes(64, 1)));
  ASSERT_TRUE(controller_.SendOut(kHidOut, Bytes(64, 2)));
  for (int i = 0; i < 5; ++i) ASSERT_EQ(Send(Packet(8, 1)), Status::kOk);
  controller_.BusReset();
  EXPECT_FALSE(device_.configured());
  EXPECT_EQ(device_.address(), 0);
  Bytes received;
  EXPECT_EQ(Receive(&received), Status::kUnavailable);
  EXPECT_EQ(Send(Packet(8, 1)), Status::kFailedPrecondition);
  // After a new enumeration nothing of the old session comes out, and replies go to bulk again.
  Enumerate();
  controller_.StartOfFrame();
  EXPECT_FALSE(controller_.TakeIn(kBulkIn).has_value());
  EXPECT_FALSE(controller_.TakeIn(kHidIn).has_value());
  EXPECT_EQ(Receive(&received), Status::kUnavailable);
  ASSERT_EQ(Send(Packet(8, 30)), Status::kOk);
  controller_.StartOfFrame();
  EXPECT_EQ(controller_.TakeIn(kBulkIn), Packet(8, 30));
}

TEST_F(UsbDeviceTest, SetConfigurationAgainResetsEndpointsAndQueues) {
  Enumerate();
  ASSERT_EQ(Send(Packet(8, 1)), Status::kOk);
  ASSERT_TRUE(Write(0x02, 3, kFeatureEndpointHalt, kBulkIn).ok());
  ASSERT_TRUE(Write(0x00, 9, 1, 0).ok());
  EXPECT_FALSE(device_.endpoint_halted(kBulkIn));
  EXPECT_FALSE(controller_.Stalled(kBulkIn));
  controller_.StartOfFrame();
  EXPECT_FALSE(controller_.TakeIn(kBulkIn).has_value());
}

}  // namespace
}  // namespace magav::usb
