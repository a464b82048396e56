// Built only with TPTDG_SANITIZE. LeakSanitizer asks every process for its default suppressions
// through this hook, so the test programs, the tools they run and CMake's test discovery all get
// the same list, with no environment to set up.
//
// Each entry is a third-party library that keeps allocations for the life of the process
// (number caches, type registries, font caches, driver state): still reachable by design, not
// leaks of ours.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libcln.so\n"
         "leak:libginac.so\n"
         // GiNaC's object a header template allocates (inlined into our code, so the entry above
         // misses it) is lost when its own evaluation throws: 0^sqrt(-1)^2 divides by zero inside
         // power::eval, found by fuzzing. Our code holds GiNaC objects only through its counted ex.
         "leak:GiNaC::dynallocate\n"
         "leak:libfontconfig.so\n"
         "leak:libglib-2.0.so\n"
         "leak:libgobject-2.0.so\n"
         "leak:libpango-1.0.so\n"
         "leak:libpangoft2-1.0.so\n"
         "leak:libharfbuzz.so\n"
         "leak:libgallium\n"
         "leak:libOSMesa.so\n"
         "leak:libLLVM\n"
         "leak:libx264.so\n"
         // Cairo 1.16's PostScript surface (EPS output) loses about 2 KB per object inside the
         // library, with every surface of ours finished and destroyed (renderer/cairo_canvas.cpp).
         // Debian ships no symbols for libcairo, so the entry names the whole library.
         "leak:libcairo.so\n";
}
