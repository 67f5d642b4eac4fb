/* STM32F405RG (QEMU netduinoplus2): 1 MiB flash, 112 + 16 KiB contiguous SRAM, 64 KiB CCM (RM0090 2.3).
   CCM is not used: it is not reachable by DMA and gains nothing here. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 1024K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
  CCM   (rw)  : ORIGIN = 0x10000000, LENGTH = 64K
}
INCLUDE stm32f4_sections.ld
