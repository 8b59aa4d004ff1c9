#pragma once
// Error type shared by every reader and writer of the io component.

#include <stdexcept>
#include <string>

namespace dem::io {

/// Thrown by dem::io on any read, write or format failure. The message names
/// the file and, for parse errors, the line (binary STL: the triangle index),
/// so a user can go straight to the offending input.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace dem::io
