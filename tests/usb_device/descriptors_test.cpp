// The descriptors against bytes written out by hand from USB 2.0 chapter 9, HID 1.11 and the Microsoft OS 2.0
// descriptor specification, with the identity numbers of usb_ids.h.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "magav/usb/usb_descriptors.h"

namespace magav::usb {
namespace {

using Bytes = std::vector<uint8_t>;

template <typename Array>
Bytes ToBytes(const Array& a) {
  return Bytes(a.begin(), a.end());
}

Bytes Utf16(const std::string& text) {
  Bytes out;
  for (const char c : text) {
    out.push_back(static_cast<uint8_t>(c));
    out.push_back(0);
  }
  return out;
}

TEST(UsbDescriptors, DeviceDescriptorIsUsb21WithTheProjectIds) {
  const Bytes expected = {
      0x12, 0x01,  // bLength 18, DEVICE
      0x10, 0x02,  // bcdUSB 2.10
      0x00, 0x00, 0x00,  // class, subclass, protocol: per interface
      0x40,        // bMaxPacketSize0 64
      0x09, 0x12,  // idVendor 0x1209 (pid.codes)
      0x06, 0x00,  // idProduct 0x0006
      0x10, 0x00,  // bcdDevice 0.1.0 -> 0x0010
      0x01, 0x02, 0x03,  // iManufacturer, iProduct, iSerialNumber
      0x01,        // bNumConfigurations
  };
  EXPECT_EQ(ToBytes(kDeviceDescriptor), expected);
}

TEST(UsbDescriptors, BcdDeviceEncodesTheVersionInDecimalDigits) {
  EXPECT_EQ(detail::BcdDevice(0, 1, 0), 0x0010);
  EXPECT_EQ(detail::BcdDevice(12, 3, 4), 0x1234);
  EXPECT_EQ(detail::BcdDevice(1, 0, 9), 0x0109);
}

TEST(UsbDescriptors, ConfigurationDescriptorByteForByte) {
  const Bytes expected = {
      // configuration: 9 bytes, wTotalLength 64, 2 interfaces, value 1, no string, bus powered, 100 mA
      0x09, 0x02, 0x40, 0x00, 0x02, 0x01, 0x00, 0x80, 0x32,
      // interface 0, alt 0, 2 endpoints, class HID (3), no subclass/protocol, no string
      0x09, 0x04, 0x00, 0x00, 0x02, 0x03, 0x00, 0x00, 0x00,
      // HID descriptor: bcdHID 1.11, country 0, 1 descriptor: REPORT (0x22), 25 bytes
      0x09, 0x21, 0x11, 0x01, 0x00, 0x01, 0x22, 0x19, 0x00,
      // endpoint 0x81 interrupt, 64 bytes, 1 ms
      0x07, 0x05, 0x81, 0x03, 0x40, 0x00, 0x01,
      // endpoint 0x01 interrupt, 64 bytes, 1 ms
      0x07, 0x05, 0x01, 0x03, 0x40, 0x00, 0x01,
      // interface 1, alt 0, 2 endpoints, vendor class 0xFF
      0x09, 0x04, 0x01, 0x00, 0x02, 0xFF, 0x00, 0x00, 0x00,
      // endpoint 0x82 bulk 64, endpoint 0x02 bulk 64 (bInterval ignored for full-speed bulk)
      0x07, 0x05, 0x82, 0x02, 0x40, 0x00, 0x00,
      0x07, 0x05, 0x02, 0x02, 0x40, 0x00, 0x00,
  };
  EXPECT_EQ(expected.size(), 64u);
  EXPECT_EQ(ToBytes(kConfigurationDescriptor), expected);
}

TEST(UsbDescriptors, ConfigurationWalksAsAChainWhoseLengthsAddUpToWTotalLength) {
  const Bytes config = ToBytes(kConfigurationDescriptor);
  size_t at = 0;
  int interfaces = 0;
  std::vector<uint8_t> endpoints;
  while (at < config.size()) {
    ASSERT_GE(config[at], 2);
    if (config[at + 1] == 0x04) ++interfaces;
    if (config[at + 1] == 0x05) endpoints.push_back(config[at + 2]);
    at += config[at];
  }
  EXPECT_EQ(at, static_cast<size_t>(config[2] | (config[3] << 8)));
  EXPECT_EQ(interfaces, config[4]);
  EXPECT_EQ(interfaces, 2);
  EXPECT_EQ(endpoints, (std::vector<uint8_t>{protocol::usb::kHidInEndpoint, protocol::usb::kHidOutEndpoint,
                                             protocol::usb::kBulkInEndpoint, protocol::usb::kBulkOutEndpoint}));
}

TEST(UsbDescriptors, HidReportDescriptorDeclaresVendor64ByteReportsWithoutId) {
  const Bytes expected = {0x06, 0x00, 0xFF, 0x09, 0x01, 0xA1, 0x01, 0x09, 0x02, 0x15, 0x00, 0x26, 0xFF,
                          0x00, 0x75, 0x08, 0x95, 0x40, 0x81, 0x02, 0x09, 0x03, 0x91, 0x02, 0xC0};
  EXPECT_EQ(ToBytes(kHidReportDescriptor), expected);
  // No Report ID item (tag 0x85) anywhere: reports are sent without an ID byte.
  for (size_t i = 0; i < kHidReportDescriptor.size(); ++i) EXPECT_NE(kHidReportDescriptor[i], 0x85) << i;
  // The HID descriptor names its length.
  EXPECT_EQ(kConfigurationDescriptor[kHidClassDescriptorOffset + 7], kHidReportDescriptor.size());
}

TEST(UsbDescriptors, StringsAreUtf16LittleEndian) {
  EXPECT_EQ(ToBytes(kLanguageIdDescriptor), (Bytes{0x04, 0x03, 0x09, 0x04}));
  Bytes manufacturer = {static_cast<uint8_t>(2 + 2 * 13), 0x03};
  const Bytes text = Utf16("magav project");
  manufacturer.insert(manufacturer.end(), text.begin(), text.end());
  EXPECT_EQ(ToBytes(kManufacturerStringDescriptor), manufacturer);
  EXPECT_EQ(kProductStringDescriptor[0], 2 + 2 * std::string("magav induction magnetometer").size());
  EXPECT_EQ(kProductStringDescriptor[2], 'm');
  EXPECT_EQ(kProductStringDescriptor[3], 0);
}

TEST(UsbDescriptors, SerialNumberIsTheUniqueIdInUppercaseHex) {
  const uint8_t unique_id[12] = {0x00, 0x1F, 0x2E, 0x3D, 0x4C, 0x5B, 0x6A, 0x79, 0x88, 0x97, 0xA6, 0xFF};
  UsbDeviceIdentity identity{};
  FormatSerialNumber(unique_id, identity.serial_number);
  EXPECT_STREQ(identity.serial_number, "001F2E3D4C5B6A798897A6FF");

  uint8_t descriptor[kSerialNumberStringDescriptorSize];
  MakeSerialNumberStringDescriptor(identity, descriptor);
  Bytes expected = {50, 0x03};
  const Bytes text = Utf16("001F2E3D4C5B6A798897A6FF");
  expected.insert(expected.end(), text.begin(), text.end());
  EXPECT_EQ(Bytes(descriptor, descriptor + sizeof descriptor), expected);
}

TEST(UsbDescriptors, BosHoldsTheMicrosoftOs20PlatformCapability) {
  const Bytes expected = {
      0x05, 0x0F, 0x21, 0x00, 0x01,  // BOS: 5 bytes, total 33, one capability
      0x1C, 0x10, 0x05, 0x00,        // 28 bytes, DEVICE CAPABILITY, PLATFORM, reserved
      // MS OS 2.0 platform capability UUID {D8DD60DF-4589-4CC7-9CD2-659D9E648A9F}
      0xDF, 0x60, 0xDD, 0xD8, 0x89, 0x45, 0xC7, 0x4C, 0x9C, 0xD2, 0x65, 0x9D, 0x9E, 0x64, 0x8A, 0x9F,
      0x00, 0x00, 0x03, 0x06,  // dwWindowsVersion 0x06030000 (Windows 8.1)
      0xB2, 0x00,              // wMSOSDescriptorSetTotalLength 178
      kMsVendorCode, 0x00,     // bMS_VendorCode, bAltEnumCode
  };
  EXPECT_EQ(ToBytes(kBosDescriptor), expected);
}

TEST(UsbDescriptors, MicrosoftOs20SetGivesInterface1WinUsbAndAnInterfaceGuid) {
  const Bytes set = ToBytes(kMsOs20DescriptorSet);
  ASSERT_EQ(set.size(), 0xB2u);
  // Set header: wLength 10, MS_OS_20_SET_HEADER_DESCRIPTOR (0), Windows 8.1, wTotalLength 178.
  EXPECT_EQ(Bytes(set.begin(), set.begin() + 10), (Bytes{0x0A, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x06, 0xB2, 0x00}));
  // Configuration subset header: 8, type 1, configuration index 0, reserved, subset length 168.
  EXPECT_EQ(Bytes(set.begin() + 10, set.begin() + 18), (Bytes{0x08, 0x00, 0x01, 0x00, 0x00, 0x00, 0xA8, 0x00}));
  // Function subset header: 8, type 2, first interface 1, reserved, subset length 160.
  EXPECT_EQ(Bytes(set.begin() + 18, set.begin() + 26), (Bytes{0x08, 0x00, 0x02, 0x00, 0x01, 0x00, 0xA0, 0x00}));
  // Compatible ID: 20 bytes, type 3, "WINUSB" padded to 8, sub-compatible ID all zero.
  EXPECT_EQ(Bytes(set.begin() + 26, set.begin() + 46),
            (Bytes{0x14, 0x00, 0x03, 0x00, 'W', 'I', 'N', 'U', 'S', 'B', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  // Registry property: 132 bytes, type 4, REG_MULTI_SZ (7), name length 42, "DeviceInterfaceGUIDs\0",
  // data length 80, "{GUID}\0\0".
  EXPECT_EQ(Bytes(set.begin() + 46, set.begin() + 54), (Bytes{0x84, 0x00, 0x04, 0x00, 0x07, 0x00, 0x2A, 0x00}));
  Bytes name = Utf16("DeviceInterfaceGUIDs");
  name.insert(name.end(), {0, 0});
  EXPECT_EQ(Bytes(set.begin() + 54, set.begin() + 96), name);
  EXPECT_EQ(Bytes(set.begin() + 96, set.begin() + 98), (Bytes{0x50, 0x00}));
  Bytes data = Utf16(kDeviceInterfaceGuid);
  data.insert(data.end(), {0, 0, 0, 0});
  EXPECT_EQ(Bytes(set.begin() + 98, set.end()), data);
}

}  // namespace
}  // namespace magav::usb
