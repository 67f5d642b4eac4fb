#include "magav/drivers/stm32f4/usart_host_link.h"

#include "magav/mcu/stm32f4/nvic.h"

namespace magav::drivers::stm32f4 {

namespace usart = mcu::stm32f4::usart;

namespace {
// Orders the ring's data against its (volatile) index for the compiler; one core, so nothing more is needed.
inline void CompilerBarrier() { __asm volatile("" ::: "memory"); }
}  // namespace

void UsartHostLink::Start(uint32_t pclk_hz, uint32_t baud) {
  usart_.cr1 = 0;
  usart_.brr = usart::Brr(pclk_hz, baud);
  usart_.cr2 = 0;
  usart_.cr3 = 0;
  usart_.cr1 = usart::kCr1Enable | usart::kCr1TxEnable | usart::kCr1RxEnable | usart::kCr1RxNotEmptyInterrupt;
}

void UsartHostLink::HandleInterrupt() {
  const uint32_t status = usart_.sr;
  if ((status & (usart::kSrRxNotEmpty | usart::kSrOverrun)) != 0) {
    // Reading DR after SR clears RXNE and ORE.
    const auto byte = static_cast<uint8_t>(usart_.dr);
    if ((status & usart::kSrOverrun) != 0) ++counters_.rx_overruns;
    if (rx_head_ - rx_tail_ < kRxRingBytes) {
      rx_ring_[rx_head_ % kRxRingBytes] = byte;
      CompilerBarrier();
      rx_head_ = rx_head_ + 1;
    } else {
      ++counters_.rx_ring_full;
    }
  }
  if ((usart_.cr1 & usart::kCr1TxEmptyInterrupt) != 0 && (status & usart::kSrTxEmpty) != 0) {
    TransmitWhileEmpty();
  }
}

void UsartHostLink::TransmitWhileEmpty() {
  // One byte per TXE on a real UART; an emulated one may take several at once. Bounded by the ring.
  for (size_t i = 0; i < kTxRingBytes && tx_tail_ != tx_head_; ++i) {
    if ((usart_.sr & usart::kSrTxEmpty) == 0) return;
    usart_.dr = tx_ring_[tx_tail_ % kTxRingBytes];
    tx_tail_ = tx_tail_ + 1;
  }
  if (tx_tail_ == tx_head_) usart_.cr1 = usart_.cr1 & ~usart::kCr1TxEmptyInterrupt;
}

void UsartHostLink::Pump() {
  const mcu::stm32f4::InterruptLock lock;
  TransmitWhileEmpty();
}

hal::Status UsartHostLink::DoSend(const uint8_t* packet, size_t size) {
  if (size > protocol::kMaxPacketSize) return hal::Status::kInvalidArgument;
  uint8_t frame[protocol::kMaxFrameSize];
  const size_t frame_size = protocol::EncodeFrame(packet, size, frame, sizeof frame);
  if (frame_size == 0) return hal::Status::kInvalidArgument;
  const uint32_t head = tx_head_;
  if (kTxRingBytes - (head - tx_tail_) < frame_size) return hal::Status::kResourceExhausted;
  for (size_t i = 0; i < frame_size; ++i) tx_ring_[(head + i) % kTxRingBytes] = frame[i];
  const mcu::stm32f4::InterruptLock lock;
  tx_head_ = head + static_cast<uint32_t>(frame_size);
  usart_.cr1 = usart_.cr1 | usart::kCr1TxEmptyInterrupt;
  return hal::Status::kOk;
}

hal::Status UsartHostLink::DoReceive(uint8_t* buffer, size_t capacity, size_t* size) {
  for (size_t i = 0; i < kRxRingBytes && rx_tail_ != rx_head_; ++i) {
    CompilerBarrier();
    const uint8_t byte = rx_ring_[rx_tail_ % kRxRingBytes];
    rx_tail_ = rx_tail_ + 1;
    const protocol::FrameDecoder::Event event = decoder_.Push(byte);
    if (event == protocol::FrameDecoder::Event::kError) {
      ++counters_.framing_errors;
    } else if (event == protocol::FrameDecoder::Event::kFrame) {
      if (decoder_.size() > capacity) return hal::Status::kResourceExhausted;
      for (size_t b = 0; b < decoder_.size(); ++b) buffer[b] = decoder_.data()[b];
      *size = decoder_.size();
      return hal::Status::kOk;
    }
  }
  return hal::Status::kUnavailable;
}

}  // namespace magav::drivers::stm32f4
