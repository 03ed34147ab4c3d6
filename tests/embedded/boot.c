/*
 * Reset handler and vector table of the runtime's bare-metal test image:
 * copies .data from flash, zeroes .bss, enables the FPU (CPACR, CP10 and
 * CP11 full access), opens the semihosting console and runs main; main's
 * status goes back to the host through semihosting exit. A fault exits
 * with status 3 instead of hanging the emulator.
 */
#include <stdint.h>
#include <stdlib.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void initialise_monitor_handles(void);
extern int main(void);
void aef_reset_handler(void);
void aef_fault_handler(void);
void _init(void);
void _fini(void);

/* newlib's init/fini hooks (crti/crtn are not linked: -nostartfiles) */
void _init(void) {}
void _fini(void) {}

void aef_reset_handler(void)
{
    uint32_t *src = &_sidata, *dst;
    volatile uint32_t *cpacr = (volatile uint32_t *)0xE000ED88u;
    for (dst = &_sdata; dst < &_edata;) {
        *dst++ = *src++;
    }
    for (dst = &_sbss; dst < &_ebss;) {
        *dst++ = 0u;
    }
    *cpacr |= 0xFu << 20;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    initialise_monitor_handles();
    exit(main());
}

void aef_fault_handler(void)
{
    _Exit(3);
}

/* Initial stack pointer, then the exception handlers. */
__attribute__((section(".isr_vector"), used))
static void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&_estack, /* initial SP */
    aef_reset_handler,
    aef_fault_handler, /* NMI */
    aef_fault_handler, /* HardFault */
    aef_fault_handler, /* MemManage */
    aef_fault_handler, /* BusFault */
    aef_fault_handler, /* UsageFault */
    0, 0, 0, 0,
    aef_fault_handler, /* SVC */
    aef_fault_handler, /* DebugMon */
    0,
    aef_fault_handler, /* PendSV */
    aef_fault_handler, /* SysTick */
};
