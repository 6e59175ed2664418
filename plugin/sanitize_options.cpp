// Compiled into the engines' executables (bagnold-lmp, bagnold-liggghts, the
// plugin host) only in an AddressSanitizer build (BAGNOLD_SANITIZE=address...):
// malloc stacks are unwound the slow way, so a leak inside OpenMPI, LAMMPS or
// LIGGGHTS (built without frame pointers) shows its whole stack and
// tests/sanitize/lsan.supp can name the library it is in. ASAN_OPTIONS from
// the environment still win, flag by flag.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }
