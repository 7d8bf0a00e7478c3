// Finds and loads the CAD module of `gerotor export` (cad_export_module.hpp) and runs the export in it.
// Built only when the module is (GEROTOR_HAVE_CAD); the build passes the module's file name and the
// directory it is built in (GEROTOR_CAD_MODULE_NAME, GEROTOR_CAD_MODULE_DIR).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "cad_export_module.hpp"
#include "commands.hpp"
#include "support.hpp"

namespace gerotor::cli {
namespace {

/// Where to look, in order: the file $GEROTOR_CAD_MODULE names (then nothing else), or the directory of
/// the running executable (an installed gerotor), then the build's module directory (the test programs,
/// which run the command line in their own process, live elsewhere in the build).
std::vector<std::string> module_candidates() {
  std::error_code error;
  if (const char* named = std::getenv(cad_module_environment_variable); named != nullptr && *named != '\0') {
    const std::filesystem::path path = std::filesystem::absolute(named, error);  // a bare name is not a library search
    return {error ? std::string(named) : path.string()};
  }
  std::vector<std::string> candidates;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) candidates.push_back((executable.parent_path() / GEROTOR_CAD_MODULE_NAME).string());
  const std::string built = (std::filesystem::path(GEROTOR_CAD_MODULE_DIR) / GEROTOR_CAD_MODULE_NAME).string();
  if (candidates.empty() || (candidates.front() != built && !std::filesystem::equivalent(candidates.front(), built, error))) {
    candidates.push_back(built);
  }
  return candidates;
}

struct LoadedModule {
  std::string path;
  decltype(&gerotor_cad_export_entry) entry = nullptr;
};

/// Loads the first candidate that exists (or, when none does, the first, for its message) and finds
/// its entry; on failure prints the message and returns a null entry. A module that is found but
/// cannot be loaded is reported, not passed over for the next place. The module is never unloaded:
/// OpenCASCADE and TBB keep state (threads, handles) until the process ends.
LoadedModule load_module(std::ostream& err) {
  const std::vector<std::string> candidates = module_candidates();
  LoadedModule loaded{candidates.front()};
  std::error_code error;
  for (const std::string& candidate : candidates) {
    if (std::filesystem::exists(candidate, error)) {
      loaded.path = candidate;
      break;
    }
  }
  const char* failure = nullptr;
  if (void* module = ::dlopen(loaded.path.c_str(), RTLD_NOW | RTLD_LOCAL); module == nullptr) {
    failure = ::dlerror();
  } else {
    ::dlerror();  // clears any earlier message, so that a failure below is dlsym's own
    loaded.entry = reinterpret_cast<decltype(&gerotor_cad_export_entry)>(::dlsym(module, cad_export_entry_name));
    if (loaded.entry == nullptr) failure = ::dlerror();
  }
  if (loaded.entry == nullptr) {
    err << "error: export: the CAD module " << loaded.path << " could not be loaded: " << (failure != nullptr ? failure : "unknown error");
    if (!std::filesystem::exists(loaded.path, error)) {
      for (std::size_t i = 1; i < candidates.size(); ++i) err << (i == 1 ? " (nor found at " : ", ") << candidates[i];
      if (candidates.size() > 1) err << ')';
    }
    err << '\n';
  }
  return loaded;
}

}  // namespace

int run_cad_export(const CadExportRequest& request, std::ostream& out, std::ostream& err) {
  const LoadedModule module = load_module(err);
  if (module.entry == nullptr) return exit_io_error;
  CadExportReply reply;
  if (const int version = module.entry(&request, &reply); version != request.interface_version) {
    err << "error: export: the CAD module " << module.path << " has interface version " << version
        << ", this gerotor needs version " << request.interface_version << " (a module of another build?)\n";
    return exit_io_error;
  }
  err << reply.err;
  if (reply.exit_code != exit_ok) return reply.exit_code;
  return emit(out, err, reply.out);
}

}  // namespace gerotor::cli
