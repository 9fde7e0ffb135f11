#pragma once
/// @file
/// The umbrella header: everything udil offers. Each module header can also be included alone.

#include <udil/core/demonstrations.hpp>
#include <udil/core/environment.hpp>
#include <udil/core/errors.hpp>
#include <udil/core/random.hpp>
