// The JIT (jit.hpp): one LLVM ORC engine for the process, and the emitter that writes a
// Function as an LLVM function on vectors of W lanes.
//
// The emitter follows the interpreter instruction by instruction. Every IR value is a
// <W x i32> (the bits, as the interpreter keeps them); float instructions bitcast to
// <W x float> and back, which costs nothing. The active lanes, and each construct's lanes set
// aside by break, continue and return, live in allocas that LLVM's mem2reg turns into SSA
// values, as do the locals. Control flow is the interpreter's, with one difference that
// changes no result: where no lane is active, a branch goes straight to where the innermost
// construct may give lanes back (its else, its continue target or its end), as the
// interpreter's program counter does. The IR's scoping (a value is used only inside the
// construct that defines it) makes every definition dominate its uses in those blocks.
#include "facet/glsl/jit.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <vector>

#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/ExecutionEngine/Orc/ThreadSafeModule.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/TargetSelect.h>
#include <llvm/Target/TargetMachine.h>

#include "elementary.hpp"
#include "facet/glsl/textures.hpp"

namespace facet::glsl {

namespace {

// The compiled code's one call back into C++, a texture lookup, works on rows of kMaxLanes words
// (the emitter's scratch memory): the unit, the coordinates, their derivatives, the shadow
// reference and the level or bias, then the four results.
enum SampleRow : int {
  kUnitRow = 0,
  kCoordRow = 1,
  kDdxRow = 4,
  kDdyRow = 7,
  kReferenceRow = 10,
  kLodRow = 11,
  kOutRow = 12,
  kScratchRows = 16,
};

// A texture lookup in the lanes of `lanes`, as the interpreter makes it.
void sample_lanes(const LaneData* d, const Lookup* l, std::uint32_t lanes, std::uint32_t* rows) {
  const auto row = [&](int r) { return rows + r * kMaxLanes; };
  for (int k = 0; k < 4; ++k)
    std::fill(row(kOutRow + k), row(kOutRow + k + 1), k == 3 ? 0x3f800000u : 0u);
  if (d->textures == nullptr) return;
  SampleLanes s;
  s.lookup = l;
  s.lanes = lanes;
  s.unit = row(kUnitRow);
  for (int k = 0; k < l->coordinates; ++k) {
    s.coords[k] = row(kCoordRow + k);
    if (!l->explicit_lod) {
      s.ddx[k] = row(kDdxRow + k);
      s.ddy[k] = row(kDdyRow + k);
    }
  }
  if (l->shadow) s.reference = row(kReferenceRow);
  s.lod = row(kLodRow);
  for (int k = 0; k < 4; ++k) s.out[k] = row(kOutRow + k);
  d->textures->sample(s);
}

// LLVM values as elementary.hpp's number types — lanes of floats, of integers and of truth
// values — whose operators emit the instructions the scalar ones compute.
struct Reals {
  llvm::IRBuilder<>* b = nullptr;
  llvm::Value* v = nullptr;
};
struct Ints {
  llvm::IRBuilder<>* b = nullptr;
  llvm::Value* v = nullptr;
};
struct Truths {
  llvm::IRBuilder<>* b = nullptr;
  llvm::Value* v = nullptr;
};

// clang-format off
Reals constant(const Reals& like, float c) {
  return {like.b, llvm::ConstantFP::get(like.v->getType(), c)};
}
Ints constant(const Ints& like, int c) {
  return {like.b, llvm::ConstantInt::get(like.v->getType(), static_cast<std::uint64_t>(c), true)};
}
Ints ints_like(const Reals& like, llvm::Value* v) {
  return {like.b, v};
}
llvm::Type* int_type(const Reals& x) {
  return llvm::VectorType::getInteger(llvm::cast<llvm::VectorType>(x.v->getType()));
}

Reals operator+(Reals x, Reals y) {
  return {x.b, x.b->CreateFAdd(x.v, y.v)};
}
Reals operator-(Reals x, Reals y) {
  return {x.b, x.b->CreateFSub(x.v, y.v)};
}
Reals operator*(Reals x, Reals y) {
  return {x.b, x.b->CreateFMul(x.v, y.v)};
}
Reals operator/(Reals x, Reals y) {
  return {x.b, x.b->CreateFDiv(x.v, y.v)};
}
Reals operator-(Reals x) {
  return {x.b, x.b->CreateFNeg(x.v)};
}
Reals operator+(Reals x, float c) {
  return x + constant(x, c);
}
Reals operator-(Reals x, float c) {
  return x - constant(x, c);
}
Reals operator*(Reals x, float c) {
  return x * constant(x, c);
}
Reals operator-(float c, Reals x) {
  return constant(x, c) - x;
}
Reals operator+(float c, Reals x) {
  return constant(x, c) + x;
}
Reals operator/(float c, Reals x) {
  return constant(x, c) / x;
}
Truths operator<(Reals x, float c) {
  return {x.b, x.b->CreateFCmpOLT(x.v, constant(x, c).v)};
}
Truths operator>(Reals x, float c) {
  return {x.b, x.b->CreateFCmpOGT(x.v, constant(x, c).v)};
}
Truths operator>=(Reals x, float c) {
  return {x.b, x.b->CreateFCmpOGE(x.v, constant(x, c).v)};
}
Truths operator==(Reals x, float c) {
  return {x.b, x.b->CreateFCmpOEQ(x.v, constant(x, c).v)};
}
Truths operator==(Reals x, Reals y) {
  return {x.b, x.b->CreateFCmpOEQ(x.v, y.v)};
}
Ints operator+(Ints x, Ints y) {
  return {x.b, x.b->CreateAdd(x.v, y.v)};
}
Ints operator-(Ints x, Ints y) {
  return {x.b, x.b->CreateSub(x.v, y.v)};
}
Ints operator+(Ints x, int c) {
  return x + constant(x, c);
}
Ints operator-(Ints x, int c) {
  return x - constant(x, c);
}
Ints operator&(Ints x, int c) {
  return {x.b, x.b->CreateAnd(x.v, constant(x, c).v)};
}
Ints operator|(Ints x, int c) {
  return {x.b, x.b->CreateOr(x.v, constant(x, c).v)};
}
Ints operator<<(Ints x, int c) {
  return {x.b, x.b->CreateShl(x.v, constant(x, c).v)};
}
Ints operator>>(Ints x, int c) {
  return {x.b, x.b->CreateAShr(x.v, constant(x, c).v)};
}

Reals floor_of(Reals x) {
  return {x.b, x.b->CreateUnaryIntrinsic(llvm::Intrinsic::floor, x.v)};
}
Reals sqrt_of(Reals x) {
  return {x.b, x.b->CreateUnaryIntrinsic(llvm::Intrinsic::sqrt, x.v)};
}
Reals select(Truths m, Reals x, Reals y) {
  return {x.b, x.b->CreateSelect(m.v, x.v, y.v)};
}
Ints bits_of(Reals x) {
  return ints_like(x, x.b->CreateBitCast(x.v, int_type(x)));
}
Reals from_bits(Ints i) {
  auto* type = llvm::cast<llvm::VectorType>(i.v->getType());
  return {i.b, i.b->CreateBitCast(i.v, llvm::VectorType::get(i.b->getFloatTy(), type))};
}
Ints to_int(Reals x) {
  return ints_like(x, x.b->CreateFPToSI(x.v, int_type(x)));
}
Reals to_real(Ints i) {
  auto* type = llvm::cast<llvm::VectorType>(i.v->getType());
  return {i.b, i.b->CreateSIToFP(i.v, llvm::VectorType::get(i.b->getFloatTy(), type))};
}
Truths is_nan(Reals x) {
  return {x.b, x.b->CreateFCmpUNO(x.v, x.v)};
}
Truths either(Truths x, Truths y) {
  return {x.b, x.b->CreateOr(x.v, y.v)};
}
// clang-format on

// Each construct (if, loop, inlined call) as the emitter needs to know it before its end: whether
// an if has an else, and whether anything inside it sets lanes aside (break, continue, return,
// discard), after which lanes may be missing at its end.
struct Construct {
  bool has_else = false;
  bool sets_aside = false;
};

std::vector<Construct> constructs_of(const Function& f) {
  std::vector<Construct> c(f.code.size());
  std::vector<std::size_t> open;
  for (std::size_t pc = 0; pc < f.code.size(); ++pc) {
    switch (f.code[pc].op) {
      case Op::kIf:
      case Op::kLoop:
      case Op::kFunction:
        open.push_back(pc);
        break;
      case Op::kElse:
        if (!open.empty()) c[open.back()].has_else = true;
        break;
      case Op::kEndIf:
      case Op::kEndLoop:
      case Op::kEndFunction:
        if (!open.empty()) open.pop_back();
        break;
      case Op::kBreak:
      case Op::kContinue:
      case Op::kReturn:
      case Op::kDiscard:
        for (std::size_t k : open) c[k].sets_aside = true;
        break;
      default:
        break;
    }
  }
  return c;
}

class Emitter {
 public:
  Emitter(const Function& f, int width, llvm::Module& m, const std::string& name)
      : f_(f),
        w_(width),
        ctx_(m.getContext()),
        b_(ctx_),
        i32_(b_.getInt32Ty()),
        vi_(llvm::FixedVectorType::get(i32_, static_cast<unsigned>(width))),
        vf_(llvm::FixedVectorType::get(b_.getFloatTy(), static_cast<unsigned>(width))),
        vm_(llvm::FixedVectorType::get(b_.getInt1Ty(), static_cast<unsigned>(width))),
        ptr_(llvm::PointerType::get(ctx_, 0)),
        constructs_(constructs_of(f)) {
    auto* type = llvm::FunctionType::get(i32_, {i32_, ptr_, ptr_, ptr_, ptr_, ptr_, i32_}, false);
    fn_ = llvm::Function::Create(type, llvm::Function::ExternalLinkage, name, m);
    for (llvm::Argument& a : fn_->args()) a.addAttr(llvm::Attribute::NoUndef);
    mask_ = fn_->getArg(0);
    storage_[static_cast<int>(Storage::kInput)] = fn_->getArg(1);
    storage_[static_cast<int>(Storage::kOutput)] = fn_->getArg(2);
    storage_[static_cast<int>(Storage::kUniform)] = fn_->getArg(3);
    data_ = fn_->getArg(4);
    lookups_ = fn_->getArg(5);
    quads_ = fn_->getArg(6);
  }

  void emit() {
    entry_ = block("entry");
    exit_ = block("exit");
    b_.SetInsertPoint(entry_);
    active_ = alloca(vm_);
    discarded_ = alloca(vm_);
    // Rows a whole vector apart, aligned as vectors are.
    scratch_ = b_.CreateAlloca(llvm::ArrayType::get(i32_, kScratchRows * kMaxLanes));
    scratch_->setAlignment(llvm::Align(kMaxLanes * 4));
    b_.CreateStore(llvm::Constant::getNullValue(vm_), discarded_);
    b_.CreateStore(
        b_.CreateBitCast(b_.CreateTrunc(mask_, b_.getIntNTy(static_cast<unsigned>(w_))), vm_),
        active_);
    make_locals();
    values_.assign(f_.values, nullptr);
    constant_.assign(f_.values, std::nullopt);
    llvm::BasicBlock* body = block("body");
    b_.CreateCondBr(b_.CreateICmpEQ(mask_, b_.getInt32(0)), exit_, body);
    b_.SetInsertPoint(body);
    // The outputs start at 0 (Interpreter::run): stores that LLVM drops for the slots the
    // shader writes whatever its lanes do.
    for (std::uint32_t s = 0; s < f_.slot_count(Storage::kOutput); ++s)
      b_.CreateAlignedStore(llvm::Constant::getNullValue(vi_), slot_address(Storage::kOutput, s),
                            llvm::Align(4));
    for (pc_ = 0; pc_ < f_.code.size(); ++pc_) instruction(f_.code[pc_]);
    b_.CreateBr(exit_);
    b_.SetInsertPoint(exit_);
    llvm::Value* discarded = b_.CreateZExt(
        b_.CreateBitCast(b_.CreateLoad(vm_, discarded_), b_.getIntNTy(static_cast<unsigned>(w_))),
        i32_);
    b_.CreateRet(b_.CreateAnd(mask_, b_.CreateNot(discarded)));
  }

  llvm::Function* function() const { return fn_; }

 private:
  struct Frame {
    Op kind;
    Construct construct;
    llvm::Value* entry = nullptr;  // the lanes active when it began
    llvm::Value* cond = nullptr;   // an if's condition
    llvm::AllocaInst* broken = nullptr;
    llvm::AllocaInst* continued = nullptr;
    llvm::AllocaInst* iterations = nullptr;
    llvm::BasicBlock* body = nullptr;    // a loop's first block
    llvm::BasicBlock* middle = nullptr;  // an if's else, a loop's continue target
    llvm::BasicBlock* end = nullptr;     // kEndIf's, kEndLoop's, kEndFunction's
    llvm::BasicBlock* after = nullptr;   // after a loop
    bool past_middle = false;
  };

  llvm::BasicBlock* block(const char* name) { return llvm::BasicBlock::Create(ctx_, name, fn_); }

  // An alloca in the entry block, where mem2reg finds it.
  llvm::AllocaInst* alloca(llvm::Type* t) {
    llvm::IRBuilder<> at(entry_, entry_->begin());
    return at.CreateAlloca(t);
  }

  // Locals: one alloca per slot, or one array for a run of slots some instruction indexes.
  void make_locals() {
    const std::uint32_t n = f_.slot_count(Storage::kLocal);
    std::vector<std::uint32_t> group_end(n, 0);  // at a group's first slot: its end
    for (const Instruction& in : f_.code)
      if ((in.op == Op::kLoadIndexed || in.op == Op::kStoreIndexed) &&
          in.storage == Storage::kLocal && in.extent > 0)
        group_end[in.slot] = std::max(group_end[in.slot], in.slot + in.extent);
    local_ptr_.assign(n, nullptr);
    local_group_.assign(n, {nullptr, 0});
    for (std::uint32_t s = 0; s < n;) {
      std::uint32_t end = group_end[s];
      if (end == 0) {
        local_ptr_[s] = alloca(vi_);
        b_.CreateStore(llvm::Constant::getNullValue(vi_), local_ptr_[s]);
        ++s;
        continue;
      }
      for (std::uint32_t k = s; k < end; ++k) end = std::max(end, group_end[k]);
      auto* array = alloca(llvm::ArrayType::get(vi_, end - s));
      b_.CreateStore(llvm::Constant::getNullValue(array->getAllocatedType()), array);
      for (std::uint32_t k = s; k < end; ++k) {
        local_ptr_[k] = b_.CreateConstInBoundsGEP2_32(array->getAllocatedType(), array, 0, k - s);
        local_group_[k] = {array, s};
      }
      s = end;
    }
  }

  // The types a value is seen as.
  llvm::Value* bits(Value v) { return values_[v]; }
  llvm::Value* real(Value v) { return b_.CreateBitCast(values_[v], vf_); }
  llvm::Value* truth(Value v) { return b_.CreateICmpNE(values_[v], zero()); }
  llvm::Constant* zero() { return llvm::Constant::getNullValue(vi_); }
  llvm::Constant* splat(std::uint32_t x) {
    return llvm::ConstantVector::getSplat(llvm::ElementCount::getFixed(static_cast<unsigned>(w_)),
                                          b_.getInt32(x));
  }
  llvm::Value* fsplat(float x) {
    return b_.CreateBitCast(splat(std::bit_cast<std::uint32_t>(x)), vf_);
  }
  void define(Value result, llvm::Value* v) {
    if (v->getType() == vf_) v = b_.CreateBitCast(v, vi_);
    if (v->getType() == vm_) v = b_.CreateZExt(v, vi_);
    values_[result] = v;
  }

  llvm::Value* active() { return b_.CreateLoad(vm_, active_); }
  void set_active(llvm::Value* m) { b_.CreateStore(m, active_); }
  llvm::Value* any(llvm::Value* m) {
    return b_.CreateICmpNE(b_.CreateBitCast(m, b_.getIntNTy(static_cast<unsigned>(w_))),
                           b_.getIntN(static_cast<unsigned>(w_), 0));
  }
  llvm::Value* lane_bits(llvm::Value* m) {
    return b_.CreateZExt(b_.CreateBitCast(m, b_.getIntNTy(static_cast<unsigned>(w_))), i32_);
  }
  // The lanes frames [0, n) and discard have set aside.
  llvm::Value* set_aside(std::size_t n) {
    llvm::Value* k = b_.CreateLoad(vm_, discarded_);
    for (std::size_t i = 0; i < n; ++i) {
      k = b_.CreateOr(k, b_.CreateLoad(vm_, frames_[i].broken));
      k = b_.CreateOr(k, b_.CreateLoad(vm_, frames_[i].continued));
    }
    return k;
  }
  llvm::Value* but(llvm::Value* lanes, llvm::Value* aside) {
    return b_.CreateAnd(lanes, b_.CreateNot(aside));
  }

  // Where the innermost construct may give lanes back: the interpreter's jump when none is active.
  llvm::BasicBlock* resume() {
    if (frames_.empty()) return exit_;
    const Frame& f = frames_.back();
    if (f.kind == Op::kFunction) return f.end;
    if (f.kind == Op::kLoop) return f.past_middle ? f.end : f.middle;
    return !f.past_middle && f.middle != nullptr ? f.middle : f.end;
  }
  // Goes on in a new block where some lane is active, to resume() where none is.
  void continue_if_active(llvm::Value* lanes) {
    llvm::BasicBlock* next = block("active");
    b_.CreateCondBr(any(lanes), next, resume());
    b_.SetInsertPoint(next);
  }
  // After break, continue, return or discard no lane is active: to resume(), and what follows in
  // the construct goes into a block nothing reaches.
  void leave() {
    set_active(llvm::Constant::getNullValue(vm_));
    b_.CreateBr(resume());
    b_.SetInsertPoint(block("unreachable"));
  }
  Frame& innermost(Op kind) {
    for (auto f = frames_.rbegin(); f != frames_.rend(); ++f)
      if (f->kind == kind) return *f;
    return frames_.back();
  }
  void push(Op kind) {
    Frame f{kind, constructs_[pc_]};
    f.entry = active();
    f.broken = alloca(vm_);
    f.continued = alloca(vm_);
    b_.CreateStore(llvm::Constant::getNullValue(vm_), f.broken);
    b_.CreateStore(llvm::Constant::getNullValue(vm_), f.continued);
    frames_.push_back(f);
  }
  // Pops the innermost frame at its end: its lanes back but those set aside outside it.
  void pop() {
    const Frame f = frames_.back();
    frames_.pop_back();
    llvm::Value* lanes = but(f.entry, set_aside(frames_.size()));
    set_active(lanes);
    if (f.construct.sets_aside) continue_if_active(lanes);
  }

  void control(const Instruction& in) {
    switch (in.op) {
      case Op::kIf: {
        push(Op::kIf);
        Frame& f = frames_.back();
        f.cond = truth(in.a);
        f.end = block("endif");
        if (f.construct.has_else) f.middle = block("else");
        llvm::Value* lanes = b_.CreateAnd(f.entry, f.cond);
        set_active(lanes);
        llvm::BasicBlock* then = block("then");
        b_.CreateCondBr(any(lanes), then, f.middle != nullptr ? f.middle : f.end);
        b_.SetInsertPoint(then);
        break;
      }
      case Op::kElse: {
        Frame& f = frames_.back();
        b_.CreateBr(f.middle);
        b_.SetInsertPoint(f.middle);
        f.past_middle = true;
        llvm::Value* lanes = but(but(f.entry, f.cond), set_aside(frames_.size() - 1));
        set_active(lanes);
        llvm::BasicBlock* otherwise = block("otherwise");
        b_.CreateCondBr(any(lanes), otherwise, f.end);
        b_.SetInsertPoint(otherwise);
        break;
      }
      case Op::kEndIf:
      case Op::kEndFunction:
        b_.CreateBr(frames_.back().end);
        b_.SetInsertPoint(frames_.back().end);
        pop();
        break;
      case Op::kLoop: {
        push(Op::kLoop);
        Frame& f = frames_.back();
        f.iterations = alloca(i32_);
        b_.CreateStore(b_.getInt32(0), f.iterations);
        f.body = block("loop");
        f.middle = block("continue");
        f.end = block("endloop");
        f.after = block("afterloop");
        b_.CreateBr(f.body);
        b_.SetInsertPoint(f.body);
        break;
      }
      case Op::kContinueTarget: {
        Frame& f = frames_.back();
        b_.CreateBr(f.middle);
        b_.SetInsertPoint(f.middle);
        f.past_middle = true;
        b_.CreateStore(llvm::Constant::getNullValue(vm_), f.continued);
        llvm::Value* lanes =
            but(but(f.entry, b_.CreateLoad(vm_, f.broken)), set_aside(frames_.size() - 1));
        set_active(lanes);
        llvm::BasicBlock* next = block("increment");
        b_.CreateCondBr(any(lanes), next, f.end);
        b_.SetInsertPoint(next);
        break;
      }
      case Op::kEndLoop: {
        Frame& f = frames_.back();
        b_.CreateBr(f.end);
        b_.SetInsertPoint(f.end);
        b_.CreateStore(llvm::Constant::getNullValue(vm_), f.continued);
        llvm::Value* lanes =
            but(but(f.entry, b_.CreateLoad(vm_, f.broken)), set_aside(frames_.size() - 1));
        set_active(lanes);
        llvm::Value* count = b_.CreateAdd(b_.CreateLoad(i32_, f.iterations), b_.getInt32(1));
        b_.CreateStore(count, f.iterations);
        llvm::Value* again = b_.CreateAnd(
            any(lanes), b_.CreateICmpSLT(count, b_.getInt32(Interpreter::kMaxIterations)));
        b_.CreateCondBr(again, f.body, f.after);
        b_.SetInsertPoint(f.after);
        pop();
        break;
      }
      case Op::kFunction:
        push(Op::kFunction);
        frames_.back().end = block("endfunction");
        break;
      case Op::kBreak:
      case Op::kContinue:
      case Op::kReturn: {
        if (frames_.empty()) break;  // the front end puts each inside its construct
        Frame& f = innermost(in.op == Op::kReturn ? Op::kFunction : Op::kLoop);
        llvm::AllocaInst* into = in.op == Op::kContinue ? f.continued : f.broken;
        b_.CreateStore(b_.CreateOr(b_.CreateLoad(vm_, into), active()), into);
        leave();
        break;
      }
      case Op::kDiscard:
        b_.CreateStore(b_.CreateOr(b_.CreateLoad(vm_, discarded_), active()), discarded_);
        leave();
        break;
      default:
        break;
    }
  }

  // A slot's address in per-lane storage (kMaxLanes words a slot), or a uniform's.
  llvm::Value* slot_address(Storage s, std::uint32_t slot) {
    llvm::Value* base = storage_[static_cast<int>(s)];
    const std::uint32_t word = s == Storage::kUniform ? slot : slot * kMaxLanes;
    return b_.CreateConstInBoundsGEP1_32(i32_, base, word);
  }
  // An indexed instruction's index, each lane's clamped to the variable: [0, extent).
  llvm::Value* clamped_index(const Instruction& in) {
    llvm::Value* index = b_.CreateBinaryIntrinsic(llvm::Intrinsic::smax, bits(in.a), zero());
    return b_.CreateBinaryIntrinsic(llvm::Intrinsic::smin, index, splat(in.extent - 1));
  }
  // Each lane's address of slot + index (the indexed instructions; index clamped_index's).
  llvm::Value* lane_addresses(const Instruction& in, llvm::Value* index) {
    std::vector<llvm::Constant*> lane;
    for (int l = 0; l < w_; ++l) lane.push_back(b_.getInt32(static_cast<std::uint32_t>(l)));
    llvm::Value* lanes = llvm::ConstantVector::get(lane);
    if (in.storage == Storage::kLocal) {
      const auto [array, first] = local_group_[in.slot];
      llvm::Value* i = b_.CreateAdd(index, splat(in.slot - first));
      i = b_.CreateAdd(b_.CreateMul(i, splat(static_cast<std::uint32_t>(w_))), lanes);
      return b_.CreateInBoundsGEP(i32_, array, i);
    }
    llvm::Value* i = b_.CreateAdd(index, splat(in.slot));
    if (in.storage != Storage::kUniform) i = b_.CreateAdd(b_.CreateMul(i, splat(kMaxLanes)), lanes);
    return b_.CreateInBoundsGEP(i32_, storage_[static_cast<int>(in.storage)], i);
  }

  // An indexed instruction whose index is a constant as the plain one of its slot.
  Instruction at_constant_index(const Instruction& in, Op plain) const {
    Instruction i = in;
    i.op = plain;
    const auto index = static_cast<std::int32_t>(*constant_[in.a]);
    i.slot =
        in.slot + static_cast<std::uint32_t>(std::clamp<std::int64_t>(index, 0, in.extent - 1));
    if (plain == Op::kStore) i.a = in.b;
    return i;
  }

  // A uniform array indexed by a value: where every lane's index is the same (a loop over lights,
  // say), one load for all; a gather where they differ.
  void uniform_indexed(const Instruction& in) {
    const llvm::Align align(4);
    llvm::Value* index = clamped_index(in);
    llvm::Value* first = b_.CreateExtractElement(index, std::uint64_t{0});
    llvm::Value* same =
        b_.CreateICmpEQ(index, b_.CreateVectorSplat(static_cast<unsigned>(w_), first));
    llvm::Value* all =
        b_.CreateICmpEQ(b_.CreateBitCast(same, b_.getIntNTy(static_cast<unsigned>(w_))),
                        llvm::Constant::getAllOnesValue(b_.getIntNTy(static_cast<unsigned>(w_))));
    llvm::BasicBlock* one = block("uniform_index");
    llvm::BasicBlock* each = block("lane_index");
    llvm::BasicBlock* join = block("indexed");
    b_.CreateCondBr(all, one, each);
    b_.SetInsertPoint(one);
    llvm::Value* at = b_.CreateInBoundsGEP(i32_, storage_[static_cast<int>(Storage::kUniform)],
                                           b_.CreateAdd(first, b_.getInt32(in.slot)));
    llvm::Value* loaded =
        b_.CreateVectorSplat(static_cast<unsigned>(w_), b_.CreateAlignedLoad(i32_, at, align));
    b_.CreateBr(join);
    b_.SetInsertPoint(each);
    llvm::Value* gathered = b_.CreateMaskedGather(vi_, lane_addresses(in, index), align,
                                                  llvm::Constant::getAllOnesValue(vm_));
    b_.CreateBr(join);
    b_.SetInsertPoint(join);
    llvm::PHINode* v = b_.CreatePHI(vi_, 2);
    v->addIncoming(loaded, one);
    v->addIncoming(gathered, each);
    define(in.result, v);
  }

  void memory(const Instruction& in) {
    const llvm::Align align(4);
    switch (in.op) {
      case Op::kLoad:
        if (in.storage == Storage::kLocal)
          define(in.result, b_.CreateLoad(vi_, local_ptr_[in.slot]));
        else if (in.storage == Storage::kUniform)
          define(in.result,
                 b_.CreateVectorSplat(
                     static_cast<unsigned>(w_),
                     b_.CreateAlignedLoad(i32_, slot_address(in.storage, in.slot), align)));
        else
          define(in.result, b_.CreateAlignedLoad(vi_, slot_address(in.storage, in.slot), align));
        break;
      case Op::kStore:
        if (in.storage == Storage::kLocal) {
          llvm::Value* old = b_.CreateLoad(vi_, local_ptr_[in.slot]);
          b_.CreateStore(b_.CreateSelect(active(), bits(in.a), old), local_ptr_[in.slot]);
        } else {
          // A blend and a whole store rather than a masked store, which the load that reads the
          // output back after the run could not take from the store buffer. (The lanes past the
          // width are not written; the run's buffers are its thread's alone.)
          llvm::Value* at = slot_address(in.storage, in.slot);
          llvm::Value* old = b_.CreateAlignedLoad(vi_, at, align);
          b_.CreateAlignedStore(b_.CreateSelect(active(), bits(in.a), old), at, align);
        }
        break;
      case Op::kLoadIndexed:
        if (constant_[in.a]) return memory(at_constant_index(in, Op::kLoad));
        if (in.storage == Storage::kUniform) return uniform_indexed(in);
        define(in.result, b_.CreateMaskedGather(vi_, lane_addresses(in, clamped_index(in)), align,
                                                llvm::Constant::getAllOnesValue(vm_)));
        break;
      case Op::kStoreIndexed:
        if (constant_[in.a]) return memory(at_constant_index(in, Op::kStore));
        b_.CreateMaskedScatter(bits(in.b), lane_addresses(in, clamped_index(in)), align, active());
        break;
      default:
        break;
    }
  }

  // A call to the C++ function at fn.
  llvm::Value* call(void* fn, llvm::FunctionType* type, std::vector<llvm::Value*> args) {
    llvm::Value* callee =
        llvm::ConstantExpr::getIntToPtr(b_.getInt64(reinterpret_cast<std::uintptr_t>(fn)), ptr_);
    return b_.CreateCall(type, callee, args);
  }
  llvm::Value* row(int r) {
    return b_.CreateConstInBoundsGEP1_32(i32_, scratch_, static_cast<unsigned>(r * kMaxLanes));
  }

  void elementary_function(const Instruction& in) {
    define(in.result, elementary::of(in.op, Reals{&b_, real(in.a)},
                                     {&b_, operand_count(in.op) > 1 ? real(in.b) : real(in.a)})
                          .v);
  }

  void sample(const Instruction& in) {
    const Lookup& l = f_.lookups[in.slot];
    b_.CreateStore(bits(in.a), row(kUnitRow));
    for (int k = 0; k < l.coordinates; ++k) {
      const auto i = static_cast<std::size_t>(k);
      b_.CreateStore(bits(l.coords[i]), row(kCoordRow + k));
      if (!l.explicit_lod) {
        b_.CreateStore(bits(l.ddx[i]), row(kDdxRow + k));
        b_.CreateStore(bits(l.ddy[i]), row(kDdyRow + k));
      }
    }
    if (l.shadow) b_.CreateStore(bits(l.reference), row(kReferenceRow));
    b_.CreateStore(bits(l.lod), row(kLodRow));
    llvm::Value* lookup = b_.CreateConstInBoundsGEP1_32(
        llvm::ArrayType::get(b_.getInt8Ty(), sizeof(Lookup)), lookups_, in.slot);
    call(reinterpret_cast<void*>(&sample_lanes),
         llvm::FunctionType::get(b_.getVoidTy(), {ptr_, ptr_, i32_, ptr_}, false),
         {data_, lookup, lane_bits(active()), row(0)});
    for (Value k = 0; k < 4; ++k)
      values_[in.result + k] = b_.CreateLoad(vi_, row(kOutRow + static_cast<int>(k)));
  }

  // dFdx or dFdy: the quads' coarse differences, lanes as LaneData lays them out with
  // quad_row = W / 2 (JitCode::run holds to it); 0 where the lanes hold no quads.
  void derivative(const Instruction& in) {
    const int q = w_ / 2;
    const auto difference = [&](bool even_first) {
      const int even = even_first ? 0 : q, odd = q - even;
      std::vector<int> here, there;
      for (int l = 0; l < w_; ++l) {
        const int column = (l % q) & ~1;
        here.push_back(even + column);
        there.push_back(in.op == Op::kDerivX ? even + column + 1 : odd + column);
      }
      llvm::Value* a = real(in.a);
      return b_.CreateFSub(b_.CreateShuffleVector(a, there), b_.CreateShuffleVector(a, here));
    };
    llvm::Value* d = b_.CreateSelect(b_.CreateICmpEQ(quads_, b_.getInt32(1)), difference(true),
                                     difference(false));
    define(in.result, b_.CreateSelect(b_.CreateICmpEQ(quads_, b_.getInt32(0)), fsplat(0), d));
  }

  void instruction(const Instruction& in) {
    switch (in.op) {
      case Op::kConstant:
        define(in.result, splat(in.slot));
        constant_[in.result] = in.slot;
        return;
      case Op::kLoad:
      case Op::kStore:
      case Op::kLoadIndexed:
      case Op::kStoreIndexed:
        return memory(in);
      case Op::kDerivX:
      case Op::kDerivY:
        return derivative(in);
      case Op::kSample:
        return sample(in);
      default:
        break;
    }
    if (!defines_value(in.op)) return control(in);
    if (elementary::computes(in.op)) return elementary_function(in);
    define(in.result, arithmetic(in));
  }

  llvm::Value* arithmetic(const Instruction& in) {
    using llvm::Intrinsic::ID;
    const auto unary = [&](ID id) { return b_.CreateUnaryIntrinsic(id, real(in.a)); };
    const auto a = [&] { return bits(in.a); };
    const auto b = [&] { return bits(in.b); };
    const auto fa = [&] { return real(in.a); };
    const auto fb = [&] { return real(in.b); };
    const auto pick = [&](llvm::Value* c, llvm::Value* x, llvm::Value* y) {
      return b_.CreateSelect(c, x, y);
    };
    // A divisor that cannot trap: 1 where b is 0 (and, signed, where a / b overflows).
    const auto divisor = [&](bool is_signed) {
      llvm::Value* unsafe = b_.CreateICmpEQ(b(), zero());
      if (is_signed)
        unsafe = b_.CreateOr(unsafe, b_.CreateAnd(b_.CreateICmpEQ(a(), splat(0x80000000u)),
                                                  b_.CreateICmpEQ(b(), splat(0xffffffffu))));
      return pick(unsafe, splat(1), b());
    };
    const auto by_zero = [&](llvm::Value* r) {
      return pick(b_.CreateICmpEQ(b(), zero()), zero(), r);
    };
    const auto shift = [&] { return b_.CreateAnd(b(), splat(31)); };
    switch (in.op) {
      case Op::kFAdd:
        return b_.CreateFAdd(fa(), fb());
      case Op::kFSub:
        return b_.CreateFSub(fa(), fb());
      case Op::kFMul:
        return b_.CreateFMul(fa(), fb());
      case Op::kFDiv:
        return b_.CreateFDiv(fa(), fb());
      case Op::kFNeg:
        return b_.CreateXor(a(), splat(0x80000000u));
      case Op::kFAbs:
        return b_.CreateAnd(a(), splat(0x7fffffffu));
      case Op::kFSign:
        return pick(b_.CreateFCmpOGT(fa(), fsplat(0)), fsplat(1),
                    pick(b_.CreateFCmpOLT(fa(), fsplat(0)), fsplat(-1), fa()));
      case Op::kFMin:
        return pick(b_.CreateFCmpOLT(fb(), fa()), fb(), fa());
      case Op::kFMax:
        return pick(b_.CreateFCmpOLT(fa(), fb()), fb(), fa());
      case Op::kFFloor:
        return unary(llvm::Intrinsic::floor);
      case Op::kFCeil:
        return unary(llvm::Intrinsic::ceil);
      case Op::kFTrunc:
        return unary(llvm::Intrinsic::trunc);
      case Op::kFRound:
        return unary(llvm::Intrinsic::round);
      case Op::kFRoundEven:
        return unary(llvm::Intrinsic::roundeven);
      case Op::kFFract:
        return b_.CreateFSub(fa(), unary(llvm::Intrinsic::floor));
      case Op::kFMod: {
        llvm::Value* q = b_.CreateUnaryIntrinsic(llvm::Intrinsic::floor, b_.CreateFDiv(fa(), fb()));
        return b_.CreateFSub(fa(), b_.CreateFMul(fb(), q));
      }
      case Op::kFFma:
        return b_.CreateIntrinsic(llvm::Intrinsic::fma, {vf_}, {fa(), fb(), real(in.c)});
      case Op::kFSqrt:
        return unary(llvm::Intrinsic::sqrt);
      case Op::kFInverseSqrt:
        return b_.CreateFDiv(fsplat(1), unary(llvm::Intrinsic::sqrt));
      case Op::kFIsNan:
        return b_.CreateFCmpUNO(fa(), fa());
      case Op::kFIsInf:
        return b_.CreateFCmpOEQ(unary(llvm::Intrinsic::fabs),
                                fsplat(std::numeric_limits<float>::infinity()));
      case Op::kIAdd:
        return b_.CreateAdd(a(), b());
      case Op::kISub:
        return b_.CreateSub(a(), b());
      case Op::kIMul:
        return b_.CreateMul(a(), b());
      case Op::kIDiv:
        return by_zero(b_.CreateSDiv(a(), divisor(true)));
      case Op::kIMod:
        return by_zero(b_.CreateSRem(a(), divisor(true)));
      case Op::kUDiv:
        return by_zero(b_.CreateUDiv(a(), divisor(false)));
      case Op::kUMod:
        return by_zero(b_.CreateURem(a(), divisor(false)));
      case Op::kINeg:
        return b_.CreateSub(zero(), a());
      case Op::kIAbs:
        return pick(b_.CreateICmpSLT(a(), zero()), b_.CreateSub(zero(), a()), a());
      case Op::kISign:
        return pick(b_.CreateICmpSGT(a(), zero()), splat(1),
                    pick(b_.CreateICmpSLT(a(), zero()), splat(0xffffffffu), zero()));
      case Op::kIMin:
        return pick(b_.CreateICmpSLT(b(), a()), b(), a());
      case Op::kIMax:
        return pick(b_.CreateICmpSLT(a(), b()), b(), a());
      case Op::kUMin:
        return pick(b_.CreateICmpULT(b(), a()), b(), a());
      case Op::kUMax:
        return pick(b_.CreateICmpULT(a(), b()), b(), a());
      case Op::kShl:
        return b_.CreateShl(a(), shift());
      case Op::kShrS:
        return b_.CreateAShr(a(), shift());
      case Op::kShrU:
        return b_.CreateLShr(a(), shift());
      case Op::kAnd:
        return b_.CreateAnd(a(), b());
      case Op::kOr:
        return b_.CreateOr(a(), b());
      case Op::kXor:
        return b_.CreateXor(a(), b());
      case Op::kNot:
        return b_.CreateNot(a());
      case Op::kBNot:
        return b_.CreateSub(splat(1), a());
      case Op::kFEq:
        return b_.CreateFCmpOEQ(fa(), fb());
      case Op::kFNe:
        return b_.CreateFCmpUNE(fa(), fb());
      case Op::kFLt:
        return b_.CreateFCmpOLT(fa(), fb());
      case Op::kFLe:
        return b_.CreateFCmpOLE(fa(), fb());
      case Op::kFGt:
        return b_.CreateFCmpOGT(fa(), fb());
      case Op::kFGe:
        return b_.CreateFCmpOGE(fa(), fb());
      case Op::kIEq:
        return b_.CreateICmpEQ(a(), b());
      case Op::kINe:
        return b_.CreateICmpNE(a(), b());
      case Op::kILt:
        return b_.CreateICmpSLT(a(), b());
      case Op::kILe:
        return b_.CreateICmpSLE(a(), b());
      case Op::kIGt:
        return b_.CreateICmpSGT(a(), b());
      case Op::kIGe:
        return b_.CreateICmpSGE(a(), b());
      case Op::kULt:
        return b_.CreateICmpULT(a(), b());
      case Op::kULe:
        return b_.CreateICmpULE(a(), b());
      case Op::kUGt:
        return b_.CreateICmpUGT(a(), b());
      case Op::kUGe:
        return b_.CreateICmpUGE(a(), b());
      case Op::kSelect:
        return pick(truth(in.a), b(), bits(in.c));
      case Op::kIToF:
        return b_.CreateSIToFP(a(), vf_);
      case Op::kUToF:
        return b_.CreateUIToFP(a(), vf_);
      case Op::kFToI:
        return b_.CreateIntrinsic(llvm::Intrinsic::fptosi_sat, {vi_, vf_}, {fa()});
      case Op::kFToU:
        return b_.CreateIntrinsic(llvm::Intrinsic::fptoui_sat, {vi_, vf_}, {fa()});
      case Op::kBitcast:
        return a();
      default:
        return zero();  // every instruction is handled above
    }
  }

  const Function& f_;
  const int w_;
  llvm::LLVMContext& ctx_;
  llvm::IRBuilder<> b_;
  llvm::Type* i32_;
  llvm::VectorType *vi_, *vf_, *vm_;
  llvm::PointerType* ptr_;
  std::vector<Construct> constructs_;
  llvm::Function* fn_ = nullptr;
  llvm::Value *mask_ = nullptr, *data_ = nullptr, *lookups_ = nullptr, *quads_ = nullptr;
  llvm::Value* storage_[4] = {};
  llvm::BasicBlock *entry_ = nullptr, *exit_ = nullptr;
  llvm::AllocaInst *active_ = nullptr, *discarded_ = nullptr, *scratch_ = nullptr;
  std::vector<llvm::Value*> local_ptr_;
  std::vector<std::pair<llvm::AllocaInst*, std::uint32_t>> local_group_;  // array, first slot
  std::vector<llvm::Value*> values_;
  std::vector<std::optional<std::uint32_t>> constant_;  // the bits of the values that are constants
  std::vector<Frame> frames_;
  std::size_t pc_ = 0;
};

// The process's JIT: one LLJIT, the target machine the optimiser's cost model asks, and a mutex
// (programs link on any thread). Never destroyed: code may run until the process ends.
class Engine {
 public:
  static Engine* get(std::string* error) {
    static std::string failure;
    static Engine* const engine = [] { return make(&failure); }();
    if (engine == nullptr && error != nullptr) *error = failure;
    return engine;
  }

  // Optimises m and adds it; the entry points of `names`, or the error.
  llvm::Error add(std::unique_ptr<llvm::Module> m, std::unique_ptr<llvm::LLVMContext> ctx,
                  const std::vector<std::string>& names, llvm::orc::ResourceTrackerSP* tracker,
                  std::vector<void*>* entries) {
    const std::lock_guard lock(mutex_);
    m->setDataLayout(jit_->getDataLayout());
    m->setTargetTriple(jit_->getTargetTriple().str());
    optimize(*m);
    if (const char* dump = std::getenv("FACET_GLSL_DUMP"); dump != nullptr && dump[0] == '2')
      m->print(llvm::errs(), nullptr);
    *tracker = jit_->getMainJITDylib().createResourceTracker();
    if (llvm::Error e = jit_->addIRModule(*tracker, {std::move(m), std::move(ctx)})) return e;
    for (const std::string& name : names) {
      auto address = jit_->lookup(name);
      if (!address) return address.takeError();
      entries->push_back(address->toPtr<void*>());
    }
    return llvm::Error::success();
  }

  void remove(const llvm::orc::ResourceTrackerSP& tracker) {
    const std::lock_guard lock(mutex_);
    llvm::consumeError(tracker->remove());
  }

  // A name no module has used yet.
  std::string name() {
    const std::lock_guard lock(mutex_);
    return "facet_glsl_" + std::to_string(next_++);
  }

 private:
  Engine(std::unique_ptr<llvm::orc::LLJIT> jit, std::unique_ptr<llvm::TargetMachine> tm)
      : jit_(std::move(jit)), tm_(std::move(tm)) {}

  static Engine* make(std::string* failure) {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    auto host = llvm::orc::JITTargetMachineBuilder::detectHost();
    if (!host) {
      *failure = llvm::toString(host.takeError());
      return nullptr;
    }
    // The code generator's lighter level: its time is most of a shader's compile, and the
    // optimiser's O2 has done what matters for the code (measured on the benchmark's shaders).
    host->setCodeGenOptLevel(llvm::CodeGenOpt::Less);
    auto tm = host->createTargetMachine();
    if (!tm) {
      *failure = llvm::toString(tm.takeError());
      return nullptr;
    }
    auto jit = llvm::orc::LLJITBuilder().setJITTargetMachineBuilder(*host).create();
    if (!jit) {
      *failure = llvm::toString(jit.takeError());
      return nullptr;
    }
    // The C library's functions LLVM itself calls: memset for a run of output slots cleared.
    llvm::orc::SymbolMap libc;
    libc[(*jit)->mangleAndIntern("memset")] = llvm::JITEvaluatedSymbol::fromPointer(&std::memset);
    libc[(*jit)->mangleAndIntern("memcpy")] = llvm::JITEvaluatedSymbol::fromPointer(&std::memcpy);
    libc[(*jit)->mangleAndIntern("memmove")] = llvm::JITEvaluatedSymbol::fromPointer(&std::memmove);
    if (llvm::Error e = (*jit)->getMainJITDylib().define(llvm::orc::absoluteSymbols(libc))) {
      *failure = llvm::toString(std::move(e));
      return nullptr;
    }
    return new Engine(std::move(*jit), std::move(*tm));
  }

  void optimize(llvm::Module& m) {
    llvm::LoopAnalysisManager lam;
    llvm::FunctionAnalysisManager fam;
    llvm::CGSCCAnalysisManager cgam;
    llvm::ModuleAnalysisManager mam;
    llvm::PassBuilder pb(tm_.get());
    pb.registerModuleAnalyses(mam);
    pb.registerCGSCCAnalyses(cgam);
    pb.registerFunctionAnalyses(fam);
    pb.registerLoopAnalyses(lam);
    pb.crossRegisterProxies(lam, fam, cgam, mam);
    pb.buildPerModuleDefaultPipeline(llvm::OptimizationLevel::O2).run(m, mam);
  }

  std::mutex mutex_;
  std::unique_ptr<llvm::orc::LLJIT> jit_;
  std::unique_ptr<llvm::TargetMachine> tm_;
  std::uint64_t next_ = 0;
};

}  // namespace

struct JitCode::Module {
  Engine* engine = nullptr;
  llvm::orc::ResourceTrackerSP tracker;
};

std::unique_ptr<JitCode> JitCode::compile(const Function& f, std::string* error, unsigned widths) {
  const auto start = std::chrono::steady_clock::now();
  Engine* engine = Engine::get(error);
  if (engine == nullptr) return nullptr;
  auto ctx = std::make_unique<llvm::LLVMContext>();
  auto m = std::make_unique<llvm::Module>("glsl", *ctx);
  const std::string base = engine->name();
  std::vector<std::string> names;
  std::vector<std::size_t> slots;  // each name's width, as an index of kWidths
  for (std::size_t k = 0; k < std::size(kWidths); ++k) {
    if (!(widths >> k & 1)) continue;
    names.push_back(base + "_w" + std::to_string(kWidths[k]));
    slots.push_back(k);
    Emitter e(f, kWidths[k], *m, names.back());
    e.emit();
  }
  std::string problems;
  llvm::raw_string_ostream out(problems);
  if (llvm::verifyModule(*m, &out)) {
    *error = "the JIT made invalid code: " + out.str();
    return nullptr;
  }
  std::unique_ptr<JitCode> code(new JitCode);
  code->f_ = &f;
  code->module_ = std::make_unique<Module>();
  code->module_->engine = engine;
  std::vector<void*> entries;
  if (llvm::Error e =
          engine->add(std::move(m), std::move(ctx), names, &code->module_->tracker, &entries)) {
    *error = llvm::toString(std::move(e));
    return nullptr;
  }
  for (std::size_t k = 0; k < entries.size(); ++k)
    code->entries_[slots[k]] = reinterpret_cast<Entry>(entries[k]);
  code->compile_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return code;
}

JitCode::~JitCode() {
  if (module_ && module_->tracker) module_->engine->remove(module_->tracker);
}

bool JitCode::run(unsigned mask, const LaneData& d, unsigned* kept) const {
  const int first = width_for(mask, d);
  if (first < 0) return false;
  for (auto k = static_cast<std::size_t>(first); k < std::size(kWidths); ++k)
    if (entries_[k] != nullptr) return run_width(k, mask, d, kept);
  return false;
}

bool jit_enabled() {
  static const bool enabled = [] {
    const char* v = std::getenv("FACET_GLSL_JIT");
    return v == nullptr || std::strcmp(v, "0") != 0;
  }();
  return enabled;
}

}  // namespace facet::glsl
