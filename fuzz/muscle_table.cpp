// A table of muscle values (formats/mot.md, "Muscle tables"), as simulate reads it for the
// sample forefinger's rig: as activations (--activations) and as force scales
// (--force-scale-curves).
#include "formats/muscle_table.h"
#include "formats/mot.h"
#include "formats/rig_file.h"
#include "fuzz/fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sinew::Rig rig =
      sinew::read_rig_file(sinew::fuzz::source_root() + "/tests/data/fixtures/forefinger.rig");
  sinew::fuzz::refuses_cleanly([&] {
    const sinew::MotFile table = sinew::parse_mot("fuzz.sto", sinew::fuzz::text_of(data, size));
    for (sinew::MuscleTableKind kind :
         {sinew::MuscleTableKind::Activation, sinew::MuscleTableKind::ForceScale}) {
      sinew::fuzz::refuses_cleanly([&] { sinew::muscle_curves(rig, table.table, kind); });
    }
  });
  return 0;
}
