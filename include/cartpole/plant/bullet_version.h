#pragma once
// The Bullet library this program is built with, for provenance records.

namespace cartpole {

// BT_BULLET_VERSION of the headers, e.g. 324 for 3.24.
[[nodiscard]] int bullet_header_version();

}  // namespace cartpole
