// A MuJoCo model (MJCF), as `rig-import mjcf` imports it: MuJoCo loads and compiles the file,
// sinew makes the rig, MuJoCo must accept the rig's own export, and the import's report is
// written (in memory; nothing reaches the disk).
#include "app/import.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sinew::fuzz::InputFile input(data, size, "model.xml");
  sinew::MjcfImportRequest request;
  request.model = input.path();
  request.output = "model.rig";
  request.report = "model.report";
  sinew::fuzz::refuses_cleanly([&] { sinew::import_mjcf_rig(request); });
  return 0;
}
