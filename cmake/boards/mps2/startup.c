/* Cortex-M start-up for pixlit's test executables on QEMU mps2-an385/an386/an500/an505 with
 * newlib's rdimon (semihosting) runtime. Board support only: never part of the library.
 *  - vector table at 0x0 (VTOR reset value on these boards)
 *  - Reset_Handler enables the FPU when compiled for one (CPACR CP10/CP11;
 *    without it the first FP instruction raises a UsageFault), then jumps to
 *    newlib's rdimon crt0 `_start`, which zeroes .bss, asks QEMU for the heap
 *    and stack (SYS_HEAPINFO), builds argv from SYS_GET_CMDLINE (QEMU's
 *    -semihosting-config ...,arg=...), runs constructors, calls main() and
 *    exit(); exit(n) reaches the host as QEMU's exit status (SYS_EXIT_EXTENDED).
 *  - any fault prints its name + CFSR/HFSR/stacked PC and leaves QEMU with
 *    status 1 (SYS_EXIT, ADP_Stopped_RunTimeError) instead of hanging.
 * Compile as C (or C++: the names are extern "C"). */
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

extern void _start(void);           /* newlib: rdimon-crt0.o */
extern uint32_t __StackTop;         /* linker script */

void Reset_Handler(void) __attribute__((naked, noreturn));
void Reset_Handler(void) {
    __asm volatile(
#if defined(__ARM_FP)
        "ldr r0, =0xE000ED88 \n"    /* CPACR */
        "ldr r1, [r0]        \n"
        "orr r1, r1, #(0xF << 20) \n"
        "str r1, [r0]        \n"
        "dsb                 \n"
        "isb                 \n"
#endif
        "ldr r0, =__StackTop \n"
        "mov sp, r0          \n"
        "b _start            \n");
}

static uint32_t sh_call(uint32_t op, const void *arg) {
    register uint32_t r0 __asm("r0") = op;
    register const void *r1 __asm("r1") = arg;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
static void sh_puts(const char *s) { sh_call(0x04, s); }          /* SYS_WRITE0 */
static void sh_hex(const char *name, uint32_t v) {
    char buf[24]; int i = 0;
    while (*name) buf[i++] = *name++;
    for (int s = 28; s >= 0; s -= 4) buf[i++] = "0123456789abcdef"[(v >> s) & 0xF];
    buf[i++] = ' '; buf[i] = 0; sh_puts(buf);
}

/* The doctest test case that is running (tests/support/test_main.cpp sets it); weak, so a
 * program without it links too. */
extern const char *volatile pixlit_current_test __attribute__((weak));

/* called with the fault name and the SP at fault entry */
__attribute__((noreturn, used)) void fault_report(const char *what, const uint32_t *frame) {
    sh_puts("\n*** ");
    sh_puts(what);
    sh_hex(" CFSR=", *(volatile uint32_t *)0xE000ED28);
    sh_hex("HFSR=", *(volatile uint32_t *)0xE000ED2C);
    uint32_t f = (uint32_t)frame;
    if ((f & 7u) == 0 && f >= 0x20000000u && f < 0xA0000000u)   /* looks like RAM */
        sh_hex("PC=", frame[6]);                                  /* stacked PC */
    if (&pixlit_current_test != 0 && pixlit_current_test != 0) {
        sh_puts("in test case: ");
        sh_puts(pixlit_current_test);
    }
    sh_puts("\n");
    sh_call(0x18, (const void *)0x20023);   /* SYS_EXIT, ADP_Stopped_RunTimeError */
    for (;;) {}
}

/* naked: the fault may come from a broken SP, so take a fresh one first */
#define FAULT_HANDLER(fn, text)                                             \
    void fn(void) __attribute__((naked));                                   \
    void fn(void) {                                                         \
        __asm volatile("mrs r1, msp          \n"                            \
                       "ldr r0, =__StackTop  \n"                            \
                       "sub r0, r0, #256     \n"                            \
                       "mov sp, r0           \n"                            \
                       "ldr r0, =1f          \n"                            \
                       "b fault_report       \n"                            \
                       ".pushsection .rodata \n"                            \
                       "1: .asciz \"" text "\"\n"                           \
                       ".popsection          \n");                          \
    }
FAULT_HANDLER(HardFault_Handler,  "HardFault")
FAULT_HANDLER(MemManage_Handler,  "MemManage fault")
FAULT_HANDLER(BusFault_Handler,   "BusFault")
FAULT_HANDLER(UsageFault_Handler, "UsageFault")
FAULT_HANDLER(Default_Handler,    "unexpected interrupt")

typedef void (*vector_t)(void);
__attribute__((section(".isr_vector"), used))
const vector_t g_vectors[16 + 32] = {
    (vector_t)(&__StackTop),
    Reset_Handler,
    Default_Handler,      /* NMI */
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    0, 0, 0, 0,
    Default_Handler,      /* SVC */
    Default_Handler,      /* DebugMon */
    0,
    Default_Handler,      /* PendSV */
    Default_Handler,      /* SysTick */
    /* 32 external IRQs */
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler,
};

#ifdef __cplusplus
}
#endif
