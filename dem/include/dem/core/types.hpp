#pragma once
/// \file types.hpp
/// Basic types of the DEM engine. All quantities are SI (m, kg, s, N, Pa).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace dem {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Index = std::uint32_t;   ///< storage index (changes when particles are reordered)
using Id = std::uint64_t;      ///< stable global particle id

/// An error in the user's input (configuration, particle data, time step).
/// The message names the file, line and key where known.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A state that must not be continued from (NaN, lost contact, ...).
class StateError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

constexpr double pi = 3.14159265358979323846;

}  // namespace dem
