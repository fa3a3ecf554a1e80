// Preloaded (LD_PRELOAD) only in the sanitizer run, never linked into anything:
// dlclose does nothing, so the shared objects the Vulkan loader unloads in
// vkDestroyInstance (the validation layer, the driver) stay mapped until
// LeakSanitizer checks at exit. Their leaks are then reported with stacks that
// name their libraries, which lsan.supp suppresses by name; unloaded, the frames
// point into unmapped memory and no suppression can match them.
int dlclose(void* handle);

int dlclose(void* handle) {
  (void)handle;
  return 0;
}
