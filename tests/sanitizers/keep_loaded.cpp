// Preloaded by the asan test preset (CMakePresets.json): dlclose() does nothing, so the Vulkan loader cannot unload
// the driver and the layers it opened. LeakSanitizer reports at exit, and a leak inside a library unloaded by then
// cannot be traced to it: the report names whatever is mapped at that address now, and tests/sanitizers/lsan.supp
// could not suppress the leaks of Mesa's lavapipe and of the validation layer without hiding the project's own.
// Built without sanitizers, so that preloading it into the shells and tools the tests start changes nothing else.
extern "C" int dlclose(void* handle) {
  (void)handle;
  return 0;
}
