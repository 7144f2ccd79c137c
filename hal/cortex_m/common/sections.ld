/* Output sections shared by every Cortex-M board; the board's memory.ld defines FLASH, RAM and __stack_size__
   and includes this file. */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text :
  {
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH

  /* Must stay empty: C++ exceptions are off. The image gate checks it. */
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH

  /* Must stay empty: every static object is constant-initialised. Reset_Handler stops if it is not. */
  .init_array :
  {
    __init_array_start = .;
    KEEP(*(.init_array*))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start__ = .;
    *(.data*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    __stack_limit__ = .;
    . = . + __stack_size__;
    __stack_top__ = .;
  } > RAM
}
