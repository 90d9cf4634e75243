// The IR's clean-up passes (passes.hpp). Control flow bounds what a pass may assume: inside an
// if the active lanes are a subset of those before it, so what was known there still holds; an
// else starts again from what held at its if; after an end (of an if, a loop iteration, a call
// with early returns) lanes come back that did not run the stores inside, so nothing is known.
#include "passes.hpp"

#include <algorithm>
#include <map>
#include <vector>

namespace facet::glsl {

namespace {

using Known = std::map<std::pair<Storage, std::uint32_t>, Value>;

Value resolve(const std::vector<Value>& replaced, Value v) {
  while (replaced[v] != v) v = replaced[v];
  return v;
}

}  // namespace

void forward_stores(Function& f) {
  std::vector<Value> replaced(f.values);
  for (Value v = 0; v < f.values; ++v) replaced[v] = v;
  Known known;
  std::vector<Known> at_if;
  for (Instruction& in : f.code) {
    for_each_operand(f, in, [&](Value& v) { v = resolve(replaced, v); });
    const std::pair key{in.storage, in.slot};
    switch (in.op) {
      case Op::kLoad:
        if (const auto k = known.find(key); k != known.end())
          replaced[in.result] = k->second;
        else
          known[key] = in.result;
        break;
      case Op::kStore:
        known[key] = in.a;
        break;
      case Op::kStoreIndexed:
        for (std::uint32_t s = in.slot; s < in.slot + in.extent; ++s) known.erase({in.storage, s});
        break;
      case Op::kIf:
        at_if.push_back(known);
        break;
      case Op::kElse:
        known = at_if.back();
        break;
      case Op::kEndIf:
        at_if.pop_back();
        known.clear();
        break;
      case Op::kFunction:
        break;
      default:
        if (!defines_value(in.op)) known.clear();
        break;
    }
  }
}

void remove_dead_code(Function& f) {
  for (bool changed = true; changed;) {
    changed = false;
    // The locals some load may read.
    std::vector<bool> read(f.slot_count(Storage::kLocal), false);
    for (const Instruction& in : f.code) {
      if (in.storage != Storage::kLocal) continue;
      if (in.op == Op::kLoad) read[in.slot] = true;
      if (in.op == Op::kLoadIndexed)
        std::fill(read.begin() + in.slot, read.begin() + in.slot + in.extent, true);
    }
    // Values nothing uses, from the last instruction back (a use always follows its definition).
    std::vector<bool> used(f.values, false);
    std::vector<Instruction> kept;
    for (std::size_t k = f.code.size(); k-- > 0;) {
      const Instruction& in = f.code[k];
      bool keep = !defines_value(in.op);
      for (int r = 0; r < result_count(in.op); ++r)
        keep = keep || used[in.result + static_cast<Value>(r)];
      if ((in.op == Op::kStore || in.op == Op::kStoreIndexed) && in.storage == Storage::kLocal) {
        bool any = false;
        for (std::uint32_t s = in.slot; s < in.slot + std::max(in.extent, 1u); ++s)
          any = any || read[s];
        keep = any;
      }
      if (!keep) {
        changed = true;
        continue;
      }
      Instruction copy = in;
      for_each_operand(f, copy, [&](Value& v) { used[v] = true; });
      kept.push_back(in);
    }
    std::reverse(kept.begin(), kept.end());
    f.code = std::move(kept);
  }
}

void hoist_constants(Function& f) {
  std::stable_partition(f.code.begin(), f.code.end(),
                        [](const Instruction& in) { return in.op == Op::kConstant; });
}

void optimize(Function& f) {
  forward_stores(f);
  remove_dead_code(f);
  hoist_constants(f);
}

}  // namespace facet::glsl
