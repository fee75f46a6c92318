#pragma once
// Checks urdfdom 3.0.1 cannot be trusted with, run before parseURDF sees the
// text (each found by fuzz_urdf; the inputs are kept in tests/fuzz/urdf/):
//
// - The text itself (regression_truncated_utf8.urdf). urdfdom and the
//   pre-scan parse with TinyXML 2.6.2, which in UTF-8 mode steps over a
//   character by the length its lead byte announces, whether or not the
//   bytes are there: a lead byte near the end (or before a NUL) steps it
//   past the terminator and it parses the heap beyond the string.
//   Well-formed UTF-8 without NUL bytes never lets it step past the end.
// - The element count (bounds the nesting depth). TinyXML parses nested
//   elements by recursion, about 220 bytes of stack a level: some 35000
//   levels (a 105 kB file of "<a>") overflow an 8 MiB stack. A cart-pole
//   URDF has tens of elements; at most kMaxUrdfElements are accepted.
// - '%' in attribute values (regression_percent_in_attribute.urdf). urdfdom
//   builds some error messages from attribute text (a material's name, the
//   pieces of a vector or colour, a mass) and hands them to console_bridge as
//   the printf format: "%n" writes through a garbage pointer, "%s" reads one.
// - The joints must form a tree, each link the child of at most one joint,
//   no cycle (regression_joint_cycle.urdf). urdfdom builds its link graph
//   from shared pointers and, on a cycle, rejects the model but leaks it.
// - A link's mass and inertia must be finite numbers as written: urdfdom
//   reads "nan", "inf" or "abc" as 0, and the truth's own check then said
//   "mass is 0 kg" of a mass of nan.

#include <cstddef>
#include <string>

namespace cartpole {

inline constexpr std::size_t kMaxUrdfElements = 10000;

// Throws InputError "<origin>: not a valid URDF: ..." when `xml` holds a NUL
// byte or is not well-formed UTF-8 (RFC 3629), naming the byte offset, or
// has more than kMaxUrdfElements element tags. Every '<' not followed by
// '/', '!' or '?' counts, in comments too: the count is an upper bound on
// the elements TinyXML finds, whatever it makes of the rest.
void check_urdf_text(const std::string& xml, const std::string& origin);

// Throws InputError "<origin>: not a valid URDF: ..." on a '%' in an
// attribute value (after entity decoding), a joint cycle or a link with two
// parent joints; InputError "<origin>: link 'L' mass is \"nan\" kg; allowed:
// finite and > 0" (or its inertia's, in kg m^2) on a number that is not finite. Call it on text check_urdf_text accepted. Text that is not
// XML is left to urdfdom's own message.
void prescan_urdf(const std::string& xml, const std::string& origin);

}  // namespace cartpole
