/* MPS2 AN500 (Cortex-M7) under QEMU: code in ZBT SSRAM1 at 0 (4 MiB), data and stack in SSRAM2/3 at 0x20000000
   (4 MiB). Caches are not enabled: QEMU does not model them and the BCU does not rely on them. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
__stack_size__ = 0x2000;
INCLUDE sections.ld
