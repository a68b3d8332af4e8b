// The public API of selfsim in one header.
#pragma once

#include "dsl/ast.hpp"
#include "dsl/diagnostics.hpp"
#include "dsl/lexer.hpp"
#include "dsl/names.hpp"
#include "dsl/parser.hpp"
#include "dsl/printer.hpp"
#include "engine/geometry.hpp"
#include "engine/world.hpp"
