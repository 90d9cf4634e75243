// The reference executor of the IR: instruction by instruction, lane by lane, with a stack of
// the constructs it is inside and the lanes each has set aside (break, continue, return).
#include "facet/glsl/interpreter.hpp"

#include <algorithm>
#include <bit>
#include <cassert>

#include "scalar_ops.hpp"

namespace facet::glsl {

struct Interpreter::Frame {
  Op kind;              // kIf, kLoop or kFunction
  std::uint32_t start;  // its first instruction
  unsigned entry;       // the lanes active when it began
  unsigned cond = 0;    // an if's condition
  unsigned broken = 0;  // a loop's lanes that broke, or a function's that returned
  unsigned continued = 0;
  int iterations = 0;
  bool in_else = false;
};

Interpreter::Interpreter(const Function& f) : f_(&f), match_(f.code.size(), 0) {
  // Each construct's instructions to the next one of it: kIf to its kElse or kEndIf, kElse to
  // kEndIf, kLoop to kContinueTarget, that to kEndLoop and kEndLoop back to kLoop, kFunction to
  // kEndFunction.
  std::vector<std::uint32_t> open;
  for (std::uint32_t pc = 0; pc < f.code.size(); ++pc) {
    switch (f.code[pc].op) {
      case Op::kIf:
      case Op::kLoop:
      case Op::kFunction:
        open.push_back(pc);
        break;
      case Op::kElse:
      case Op::kContinueTarget:
        match_[open.back()] = pc;
        open.back() = pc;
        break;
      case Op::kEndIf:
      case Op::kEndFunction:
        match_[open.back()] = pc;
        open.pop_back();
        break;
      case Op::kEndLoop:
        match_[open.back()] = pc;
        open.pop_back();
        break;
      default:
        break;
    }
  }
  // kEndLoop back to its kLoop: the kContinueTarget's partner's start.
  for (std::uint32_t pc = 0; pc < f.code.size(); ++pc)
    if (f.code[pc].op == Op::kLoop) match_[match_[match_[pc]]] = pc;
}

unsigned Interpreter::run(unsigned mask, const LaneData& d) const {
  const Function& code = *f_;
  thread_local std::vector<std::uint32_t> values, locals;
  values.resize(static_cast<std::size_t>(code.values) * kMaxLanes);
  locals.assign(static_cast<std::size_t>(code.slot_count(Storage::kLocal)) * kMaxLanes, 0u);
  std::fill_n(d.outputs, static_cast<std::size_t>(code.slot_count(Storage::kOutput)) * kMaxLanes,
              0u);
  std::uint32_t* v = values.data();
  const auto lanes = [&](Value x) { return v + static_cast<std::size_t>(x) * kMaxLanes; };
  thread_local std::vector<Frame> frames;
  frames.clear();
  unsigned active = mask & ((1u << kMaxLanes) - 1), discarded = 0;
  // The lanes that frames[0, n) and discard have set aside.
  const auto set_aside = [&](std::size_t n) {
    unsigned k = discarded;
    for (std::size_t i = 0; i < n; ++i) k |= frames[i].broken | frames[i].continued;
    return k;
  };
  const auto innermost = [&](Op kind) -> Frame& {
    for (auto f = frames.rbegin(); f != frames.rend(); ++f)
      if (f->kind == kind) return *f;
    return frames.back();  // the front end puts every break in a loop, every return in a call
  };
  const auto storage = [&](Storage s) -> std::uint32_t* {
    switch (s) {
      case Storage::kLocal:
        return locals.data();
      case Storage::kInput:
        return const_cast<std::uint32_t*>(d.inputs);
      case Storage::kOutput:
        return d.outputs;
      default:
        return const_cast<std::uint32_t*>(d.uniforms);
    }
  };
  std::uint32_t pc = 0;
  const std::uint32_t end = static_cast<std::uint32_t>(code.code.size());
  while (pc < end) {
    const Instruction& in = code.code[pc];
    std::uint32_t* r = lanes(in.result);
    const std::uint32_t* a = lanes(in.a);
    const std::uint32_t* b = lanes(in.b);
    const std::uint32_t* c = lanes(in.c);
    bool control = false;
    switch (in.op) {
      case Op::kConstant:
        std::fill(r, r + kMaxLanes, in.slot);
        break;
      case Op::kLoad: {
        const std::uint32_t* s = storage(in.storage);
        if (in.storage == Storage::kUniform)
          std::fill(r, r + kMaxLanes, s[in.slot]);
        else
          std::copy(s + static_cast<std::size_t>(in.slot) * kMaxLanes,
                    s + static_cast<std::size_t>(in.slot + 1) * kMaxLanes, r);
        break;
      }
      case Op::kLoadIndexed: {
        const std::uint32_t* s = storage(in.storage);
        for (int l = 0; l < kMaxLanes; ++l) {
          const auto i = static_cast<std::uint32_t>(
              std::clamp<std::int64_t>(static_cast<std::int32_t>(a[l]), 0, in.extent - 1));
          r[l] = in.storage == Storage::kUniform
                     ? s[in.slot + i]
                     : s[static_cast<std::size_t>(in.slot + i) * kMaxLanes + l];
        }
        break;
      }
      case Op::kStore: {
        std::uint32_t* s = storage(in.storage) + static_cast<std::size_t>(in.slot) * kMaxLanes;
        for (int l = 0; l < kMaxLanes; ++l)
          if (active >> l & 1) s[l] = a[l];
        break;
      }
      case Op::kStoreIndexed: {
        std::uint32_t* s = storage(in.storage);
        for (int l = 0; l < kMaxLanes; ++l) {
          if (!(active >> l & 1)) continue;
          const auto i = static_cast<std::uint32_t>(
              std::clamp<std::int64_t>(static_cast<std::int32_t>(a[l]), 0, in.extent - 1));
          s[static_cast<std::size_t>(in.slot + i) * kMaxLanes + l] = b[l];
        }
        break;
      }
      case Op::kIf: {
        unsigned cond = 0;
        for (int l = 0; l < kMaxLanes; ++l) cond |= (a[l] != 0 ? 1u : 0u) << l;
        frames.push_back({Op::kIf, pc, active, cond});
        active &= cond;
        control = true;
        break;
      }
      case Op::kElse: {
        Frame& f = frames.back();
        f.in_else = true;
        active = f.entry & ~f.cond & ~set_aside(frames.size() - 1);
        control = true;
        break;
      }
      case Op::kEndIf: {
        const unsigned entry = frames.back().entry;
        frames.pop_back();
        active = entry & ~set_aside(frames.size());
        control = true;
        break;
      }
      case Op::kLoop:
      case Op::kFunction:
        frames.push_back({in.op, pc, active});
        control = true;
        break;
      case Op::kContinueTarget: {
        Frame& f = frames.back();
        f.continued = 0;
        active = f.entry & ~f.broken & ~set_aside(frames.size() - 1);
        control = true;
        break;
      }
      case Op::kEndLoop: {
        Frame& f = frames.back();
        f.continued = 0;
        active = f.entry & ~f.broken & ~set_aside(frames.size() - 1);
        if (active != 0 && ++f.iterations < kMaxIterations) {
          pc = f.start + 1;
          continue;
        }
        const unsigned entry = f.entry;
        frames.pop_back();
        active = entry & ~set_aside(frames.size());
        control = true;
        break;
      }
      case Op::kEndFunction: {
        const unsigned entry = frames.back().entry;
        frames.pop_back();
        active = entry & ~set_aside(frames.size());
        control = true;
        break;
      }
      case Op::kBreak:
        innermost(Op::kLoop).broken |= active;
        active = 0;
        control = true;
        break;
      case Op::kContinue:
        innermost(Op::kLoop).continued |= active;
        active = 0;
        control = true;
        break;
      case Op::kReturn:
        innermost(Op::kFunction).broken |= active;
        active = 0;
        control = true;
        break;
      case Op::kDiscard:
        discarded |= active;
        active = 0;
        control = true;
        break;
      case Op::kDerivX:
      case Op::kDerivY: {
        const int w = d.quad_row;
        for (int l = 0; l < kMaxLanes; ++l) {
          if (w == 0) {
            r[l] = 0;
            continue;
          }
          const int even = d.even_row_first ? 0 : w, odd = w - even;
          const int column = (l % w) & ~1;
          const float here = std::bit_cast<float>(a[even + column]);
          const float there =
              std::bit_cast<float>(in.op == Op::kDerivX ? a[even + column + 1] : a[odd + column]);
          r[l] = std::bit_cast<std::uint32_t>(there - here);
        }
        break;
      }
      case Op::kSample: {
        const Lookup& l = code.lookups[in.slot];
        for (int k = 0; k < 4; ++k)
          std::fill(r + k * kMaxLanes, r + (k + 1) * kMaxLanes, k == 3 ? 0x3f800000u : 0u);
        if (d.textures == nullptr) break;
        SampleLanes s;
        s.lookup = &l;
        s.lanes = active;
        s.unit = a;
        for (int k = 0; k < l.coordinates; ++k) {
          s.coords[k] = lanes(l.coords[static_cast<std::size_t>(k)]);
          if (!l.explicit_lod) {
            s.ddx[k] = lanes(l.ddx[static_cast<std::size_t>(k)]);
            s.ddy[k] = lanes(l.ddy[static_cast<std::size_t>(k)]);
          }
        }
        if (l.shadow) s.reference = lanes(l.reference);
        s.lod = lanes(l.lod);
        for (int k = 0; k < 4; ++k) s.out[k] = r + k * kMaxLanes;
        d.textures->sample(s);
        break;
      }
      default: {
        [[maybe_unused]] const bool arithmetic = with_arithmetic(in.op, [&](auto op) {
          for (int l = 0; l < kMaxLanes; ++l)
            r[l] = evaluate<decltype(op)::value>(a[l], b[l], c[l]);
        });
        assert(arithmetic);
        break;
      }
    }
    if (!control || active != 0) {
      ++pc;
      continue;
    }
    // No lane is active: on to where the innermost construct may give some back.
    if (frames.empty()) break;
    const Frame& f = frames.back();
    const std::uint32_t next = match_[f.start];
    if (f.kind == Op::kIf)
      pc = !f.in_else && code.code[next].op == Op::kElse && pc < next
               ? next
               : (code.code[next].op == Op::kElse ? match_[next] : next);
    else if (f.kind == Op::kLoop)
      pc = pc < next ? next : match_[next];
    else
      pc = next;
  }
  return mask & ~discarded;
}

}  // namespace facet::glsl
