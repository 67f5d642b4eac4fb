/* STM32F411CE (WeAct Black Pill): 512 KiB flash, 128 KiB SRAM (RM0383 section 2.3). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
INCLUDE stm32f4_sections.ld
