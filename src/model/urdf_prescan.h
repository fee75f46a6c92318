#pragma once
// Checks urdfdom cannot be trusted with: before parseURDF sees the text,
// the joints must form a tree (each link the child of at most one joint, no
// cycle). urdfdom builds its link graph from shared pointers and, on a
// cycle, rejects the model but leaks the graph (found by fuzz_urdf;
// tests/fuzz/urdf/regression_joint_cycle.urdf).

#include <string>

namespace cartpole {

// Throws InputError "<origin>: ..." on a joint cycle or a link with two
// parent joints. Text that is not XML is left to urdfdom's own message.
void prescan_urdf_joints(const std::string& xml, const std::string& origin);

}  // namespace cartpole
