/* Linker script of the runtime's bare-metal test image for the MPS2 boards
 * emulated by qemu (mps2-an500: Cortex-M7, mps2-an386: Cortex-M4F): code and
 * constants in the 4 MiB at 0x0 ("flash"), data, heap and stack in the
 * 4 MiB at 0x20000000. */
ENTRY(aef_reset_handler)

MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
    .text : {
        *(.text*)
        KEEP(*(.init)) KEEP(*(.fini))
        *(.rodata*)
        . = ALIGN(8);
    } > FLASH
    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx : { __exidx_start = .; *(.ARM.exidx*) __exidx_end = .; } > FLASH
    .init_array : {
        __init_array_start = .; KEEP(*(.init_array*)) __init_array_end = .;
    } > FLASH
    .fini_array : {
        __fini_array_start = .; KEEP(*(.fini_array*)) __fini_array_end = .;
    } > FLASH
    . = ALIGN(8);
    _sidata = .;
    .data : AT(_sidata) {
        _sdata = .;
        *(.data*)
        . = ALIGN(8);
        _edata = .;
    } > RAM
    .bss (NOLOAD) : {
        _sbss = .;
        __bss_start__ = .;
        *(.bss*) *(COMMON)
        . = ALIGN(8);
        _ebss = .;
        __bss_end__ = .;
    } > RAM
    end = .;          /* start of the newlib heap (the test's printf) */
    __end__ = .;
}
