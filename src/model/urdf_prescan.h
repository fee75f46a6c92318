#pragma once
// Checks urdfdom cannot be trusted with: before parseURDF sees the text,
// the joints must form a tree (each link the child of at most one joint, no
// cycle). urdfdom builds its link graph from shared pointers and, on a
// cycle, rejects the model but leaks the graph (found by fuzz_urdf;
// tests/fuzz/urdf/regression_joint_cycle.urdf).
//
// Before that, the text itself: urdfdom and the joint scan both parse with
// TinyXML 2.6.2, which in UTF-8 mode steps over a character by the length
// its lead byte announces, whether or not the bytes are there. A lead byte
// near the end (or before a NUL) steps it past the terminator and it parses
// the heap beyond the string (found by fuzz_urdf;
// tests/fuzz/urdf/regression_truncated_utf8.urdf). Well-formed UTF-8 without
// NUL bytes never lets it step past the end.

#include <string>

namespace cartpole {

// Throws InputError "<origin>: not a valid URDF: ..." when `xml` holds a NUL
// byte or is not well-formed UTF-8 (RFC 3629), naming the byte offset.
void check_urdf_text(const std::string& xml, const std::string& origin);

// Throws InputError "<origin>: ..." on a joint cycle or a link with two
// parent joints. Text that is not XML is left to urdfdom's own message.
void prescan_urdf_joints(const std::string& xml, const std::string& origin);

}  // namespace cartpole
