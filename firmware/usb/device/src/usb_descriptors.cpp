#include "magav/usb/usb_descriptors.h"

namespace magav::usb {

void FormatSerialNumber(const uint8_t unique_id[12], char out[25]) {
  constexpr char kHexDigits[] = "0123456789ABCDEF";
  for (size_t i = 0; i < 12; ++i) {
    out[2 * i] = kHexDigits[unique_id[i] >> 4];
    out[2 * i + 1] = kHexDigits[unique_id[i] & 0x0F];
  }
  out[24] = '\0';
}

void MakeSerialNumberStringDescriptor(const UsbDeviceIdentity& identity,
                                      uint8_t out[kSerialNumberStringDescriptorSize]) {
  out[0] = static_cast<uint8_t>(kSerialNumberStringDescriptorSize);
  out[1] = descriptor_type::kString;
  bool ended = false;
  for (size_t i = 0; i < 24; ++i) {
    // Characters missing from a shorter identity are sent as '0', so the descriptor keeps its length.
    ended = ended || identity.serial_number[i] == '\0';
    out[2 + 2 * i] = static_cast<uint8_t>(ended ? '0' : identity.serial_number[i]);
    out[3 + 2 * i] = 0;
  }
}

}  // namespace magav::usb
