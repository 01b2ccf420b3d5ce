// Misbehaves by exporting no entry point: a valid shared library that exports a function,
// but not estbench_plugin_descriptor. The host must refuse it as "not an estbench plugin".
extern "C" __attribute__((visibility("default"))) int estbench_some_other_function(void) {
    return 42;
}
