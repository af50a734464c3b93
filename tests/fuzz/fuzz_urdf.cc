// libFuzzer target: URDF text through the parser and into a robot model (every kind), as
// mcsp-check and the scenario loader take it. Meshes are not read (that is an InputError).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/robot_model.h"
#include "io/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    mcsp::UrdfBodies parsed = mcsp::ParseUrdf(xml, "fuzz.urdf");
    for (const mcsp::RobotKind kind :
         {mcsp::RobotKind::kFreeBase, mcsp::RobotKind::kFixedBase, mcsp::RobotKind::kRigidObject,
          mcsp::RobotKind::kEnvironment}) {
      try {
        const mcsp::RobotModel model("fuzz", kind, parsed.bodies);
        model.MakeData();
      } catch (const mcsp::InputError&) {
      }
    }
  } catch (const mcsp::InputError&) {
  }
  return 0;
}
