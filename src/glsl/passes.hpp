// The IR's clean-up passes, run on each shader after the front end (in this order):
// loads of a slot whose value is known in force (stored or loaded before, under the same
// lanes) replaced by that value; instructions whose values nothing uses, and stores to locals
// nothing loads, removed until none are left; the constants moved first.
#pragma once

#include "facet/glsl/ir.hpp"

namespace facet::glsl {

void forward_stores(Function& f);
void remove_dead_code(Function& f);
void hoist_constants(Function& f);

// All of them.
void optimize(Function& f);

}  // namespace facet::glsl
