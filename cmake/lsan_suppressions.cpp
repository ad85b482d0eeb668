// LeakSanitizer's suppressions for the sanitizer build (GVDX_SANITIZE), linked into every
// executable so that ctest in that build needs no environment. fontconfig, which librsvg's text
// rendering loads through pango (src/gvdx/viz/svg_render.cpp), keeps its configuration and font
// caches for the life of the process and never frees them; FcFini() would, but asserts while
// pango still holds references. Nothing of gvdx's own is suppressed.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}
