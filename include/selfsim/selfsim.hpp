// The public API of selfsim in one header.
#pragma once

#include "dsl/diagnostics.hpp"
#include "engine/geometry.hpp"
#include "engine/world.hpp"
