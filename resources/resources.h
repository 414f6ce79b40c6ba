// The bench's compiled-in resources (lintel.qrc): icons under ":/icons/".
#pragma once

namespace lintel {

// Registers the resources; a static library's resources are otherwise dropped by the linker.
void InitResources();

}  // namespace lintel
