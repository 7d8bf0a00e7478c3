// A stand-in for the CLI's CAD module (cli/cad_export_module.hpp) from another build: it has the entry,
// but of interface version 0, so `gerotor export` must refuse it with a message. It touches nothing.
extern "C" __attribute__((visibility("default"))) int gerotor_cad_export_entry(const void* /*request*/, void* /*reply*/) {
  return 0;
}
