/* MPS2 AN385 (Cortex-M3) under QEMU: 4 MiB ZBT SSRAM1 at 0 holds code (the "flash" of this board), 4 MiB
   SSRAM2/3 at 0x20000000 holds data and stack. The budgets of tools/gates/budgets.txt are far below these sizes. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
__stack_size__ = 0x2000;
INCLUDE sections.ld
