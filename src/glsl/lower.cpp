// The front end's second half: glslang's checked tree to Facet's IR. Every expression becomes
// the list of its scalars (a mat4 sixteen values, column by column; a struct its members' in
// order), every variable a run of slots; user functions are inlined at each call, and control
// flow stays structured for the lane masks. What Facet does not implement yet is an error in the
// info log naming the line, never a wrong program.
#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "builder.hpp"
#include "lower.hpp"
#include "passes.hpp"

namespace facet::glsl {

namespace {

using glslang::TIntermAggregate;
using glslang::TIntermBinary;
using glslang::TIntermBranch;
using glslang::TIntermConstantUnion;
using glslang::TIntermLoop;
using glslang::TIntermSelection;
using glslang::TIntermSwitch;
using glslang::TIntermSymbol;
using glslang::TIntermTyped;
using glslang::TIntermUnary;
using glslang::TOperator;
using glslang::TType;

using Values = std::vector<Value>;

struct Unsupported {
  int line;
  std::string what;
};

[[noreturn]] void unsupported(const TIntermNode* node, std::string what) {
  throw Unsupported{node != nullptr ? node->getLoc().line : 0, std::move(what)};
}

Scalar scalar_of(const TType& t, const TIntermNode* at) {
  switch (t.getBasicType()) {
    case glslang::EbtFloat:
      return Scalar::kFloat;
    case glslang::EbtInt:
    case glslang::EbtSampler:  // a sampler's slot holds its texture unit
      return Scalar::kInt;
    case glslang::EbtUint:
      return Scalar::kUint;
    case glslang::EbtBool:
      return Scalar::kBool;
    default:
      unsupported(at, "type " + std::string(t.getBasicTypeString().c_str()));
  }
}

// The elements of an array type: its size, or for an array declared without one (the
// built-in gl_ClipDistance[], or the user's `float a[];`) the size its constant indices imply.
int array_size(const TType& t) {
  return t.isUnsizedArray() ? t.getImplicitArraySize() : t.getOuterArraySize();
}

// How many slots (scalars) a value of type t takes.
std::uint32_t slots_of(const TType& t, const TIntermNode* at) {
  if (t.isArray()) {
    if (array_size(t) <= 0) unsupported(at, "unsized array");
    return static_cast<std::uint32_t>(array_size(t)) * slots_of(TType(t, 0), at);
  }
  if (t.isStruct()) {
    std::uint32_t n = 0;
    for (const glslang::TTypeLoc& m : *t.getStruct()) n += slots_of(*m.type, at);
    return n;
  }
  if (t.getBasicType() == glslang::EbtVoid) return 0;
  if (t.isMatrix()) return static_cast<std::uint32_t>(t.getMatrixCols() * t.getMatrixRows());
  return static_cast<std::uint32_t>(t.getVectorSize());
}

// The scalar type of each slot of type t.
void scalars_of(const TType& t, const TIntermNode* at, std::vector<Scalar>& out) {
  if (t.isArray()) {
    const TType element(t, 0);
    for (int i = 0; i < array_size(t); ++i) scalars_of(element, at, out);
  } else if (t.isStruct()) {
    for (const glslang::TTypeLoc& m : *t.getStruct()) scalars_of(*m.type, at, out);
  } else if (t.getBasicType() != glslang::EbtVoid) {
    out.insert(out.end(), slots_of(t, at), scalar_of(t, at));
  }
}

std::uint32_t member_offset(const TType& t, int member, const TIntermNode* at) {
  std::uint32_t n = 0;
  for (int k = 0; k < member; ++k) n += slots_of(*(*t.getStruct())[k].type, at);
  return n;
}

SamplerKind sampler_kind(const TType& t) {
  if (t.getBasicType() != glslang::EbtSampler) return SamplerKind::kNone;
  const glslang::TSampler& s = t.getSampler();
  switch (s.dim) {
    case glslang::Esd1D:
      return s.arrayed ? (s.shadow ? SamplerKind::k1DArrayShadow : SamplerKind::k1DArray)
                       : (s.shadow ? SamplerKind::k1DShadow : SamplerKind::k1D);
    case glslang::Esd2D:
      return s.arrayed ? (s.shadow ? SamplerKind::k2DArrayShadow : SamplerKind::k2DArray)
                       : (s.shadow ? SamplerKind::k2DShadow : SamplerKind::k2D);
    case glslang::Esd3D:
      return SamplerKind::k3D;
    case glslang::EsdCube:
      return s.shadow ? SamplerKind::kCubeShadow : SamplerKind::kCube;
    case glslang::EsdRect:
      return s.shadow ? SamplerKind::k2DRectShadow : SamplerKind::k2DRect;
    case glslang::EsdBuffer:
      return SamplerKind::kBuffer;
    default:
      return SamplerKind::kNone;
  }
}

// Which storage a variable of this qualifier lives in, or none for a function's own (locals,
// parameters, globals of the shader).
std::optional<Storage> interface_storage(glslang::TStorageQualifier q) {
  switch (q) {
    case glslang::EvqVaryingIn:
    case glslang::EvqVertexId:
    case glslang::EvqInstanceId:
    case glslang::EvqFace:
    case glslang::EvqFragCoord:
    case glslang::EvqPointCoord:
      return Storage::kInput;
    case glslang::EvqVaryingOut:
    case glslang::EvqPosition:
    case glslang::EvqPointSize:
    case glslang::EvqClipVertex:
    case glslang::EvqFragColor:
    case glslang::EvqFragDepth:
      return Storage::kOutput;
    case glslang::EvqUniform:
      return Storage::kUniform;
    default:
      return std::nullopt;
  }
}

// A variable's slots, or a part of them: what an assignment writes and an l-value reads.
struct Place {
  Storage storage = Storage::kLocal;
  std::uint32_t base = 0;
  std::uint32_t extent = 0;  // the whole variable's slots, which a dynamic index stays inside
  std::vector<std::uint32_t> components;  // slots, relative to base
  std::vector<Scalar> types;              // of each component
  std::optional<Value> offset;            // a dynamic index's offset in slots, added to each
};

struct Slots {
  Storage storage = Storage::kLocal;
  std::uint32_t base = 0;
  std::uint32_t count = 0;
};

class Lowering {
 public:
  Lowering(Shader& shader, const glslang::TIntermediate& tree) : shader_(shader), tree_(tree) {}

  void run() {
    TIntermAggregate* root = tree_.getTreeRoot()->getAsAggregate();
    if (root == nullptr) unsupported(nullptr, "empty shader");
    std::vector<TIntermNode*> globals;
    for (TIntermNode* n : root->getSequence()) {
      TIntermAggregate* a = n->getAsAggregate();
      if (a != nullptr && a->getOp() == glslang::EOpFunction)
        functions_[a->getName().c_str()] = a;
      else if (a == nullptr || a->getOp() != glslang::EOpLinkerObjects)
        globals.push_back(n);
    }
    const auto main = functions_.find("main(");
    if (main == functions_.end()) unsupported(nullptr, "no main()");
    scopes_.emplace_back();
    for (TIntermNode* n : globals) statement(n);
    call(main->second, nullptr);
    shader_.code = b_.finish();
    optimize(shader_.code);
  }

 private:
  // --- variables -------------------------------------------------------------------------

  Slots& interface_variable(Storage storage, const std::string& name, const TType& type,
                            const TIntermNode* at) {
    const auto found = interface_[static_cast<int>(storage)].find(name);
    if (found != interface_[static_cast<int>(storage)].end()) return found->second;
    Slots s{storage, b_.allocate(storage, slots_of(type, at)), slots_of(type, at)};
    std::vector<Variable>& list = storage == Storage::kInput    ? shader_.inputs
                                  : storage == Storage::kOutput ? shader_.outputs
                                                                : shader_.uniforms;
    add_leaves(list, name, type, s.base, at);
    return interface_[static_cast<int>(storage)].emplace(name, s).first->second;
  }

  // The variables GL names for a value of `type` at `slot`: one per member of a struct, one per
  // element of an array of structs.
  void add_leaves(std::vector<Variable>& list, const std::string& name, const TType& type,
                  std::uint32_t slot, const TIntermNode* at) {
    if (type.isStruct() && type.isArray()) {
      const TType element(type, 0);
      const std::uint32_t n = slots_of(element, at);
      for (int i = 0; i < array_size(type); ++i)
        add_leaves(list, name + "[" + std::to_string(i) + "]", element, slot + i * n, at);
      return;
    }
    if (type.isStruct()) {
      for (std::size_t k = 0; k < type.getStruct()->size(); ++k) {
        const TType& m = *(*type.getStruct())[k].type;
        add_leaves(list, name + "." + m.getFieldName().c_str(), m,
                   slot + member_offset(type, static_cast<int>(k), at), at);
      }
      return;
    }
    if (type.isArray() && type.getArraySizes()->getNumDims() > 1)
      unsupported(at, "array of arrays in the interface");
    Variable v;
    v.name = name;
    v.scalar = scalar_of(type, at);
    v.rows = type.isMatrix() ? type.getMatrixRows() : type.getVectorSize();
    v.columns = type.isMatrix() ? type.getMatrixCols() : 1;
    v.array_size = type.isArray() ? array_size(type) : 0;
    v.sampler = sampler_kind(type);
    v.slot = slot;
    const glslang::TQualifier& q = type.getQualifier();
    if (q.hasLocation()) v.location = static_cast<int>(q.layoutLocation);
    v.interpolation = q.flat      ? Interpolation::kFlat
                      : q.nopersp ? Interpolation::kNoPerspective
                                  : Interpolation::kSmooth;
    v.used = true;
    list.push_back(std::move(v));
  }

  Slots& variable(const TIntermSymbol* s) {
    const TType& type = s->getType();
    if (const auto storage = interface_storage(type.getQualifier().storage)) {
      if (type.getBasicType() == glslang::EbtBlock)
        unsupported(s, "interface block '" + std::string(s->getName().c_str()) + "'");
      return interface_variable(*storage, s->getName().c_str(), type, s);
    }
    // Locals of the function being inlined first, then the shader's globals.
    const long long id = s->getId();
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
      const auto found = scope->find(id);
      if (found != scope->end()) return found->second;
    }
    auto& scope =
        type.getQualifier().storage == glslang::EvqGlobal ? scopes_.front() : scopes_.back();
    const std::uint32_t n = slots_of(type, s);
    return scope.emplace(id, Slots{Storage::kLocal, b_.allocate(Storage::kLocal, n), n})
        .first->second;
  }

  // --- places --------------------------------------------------------------------------------

  // Whether node names (part of) a variable: a symbol, indexed, swizzled or a member of one.
  static bool is_place(const TIntermTyped* node) {
    if (const TIntermSymbol* s = node->getAsSymbolNode())
      return s->getQualifier().storage != glslang::EvqConst;
    if (const TIntermBinary* b = node->getAsBinaryNode()) {
      switch (b->getOp()) {
        case glslang::EOpIndexDirect:
        case glslang::EOpIndexIndirect:
        case glslang::EOpIndexDirectStruct:
        case glslang::EOpVectorSwizzle:
          return is_place(b->getLeft());
        default:
          return false;
      }
    }
    return false;
  }

  static int constant_int(const TIntermTyped* node) {
    const TIntermConstantUnion* c = node->getAsConstantUnion();
    if (c == nullptr) unsupported(node, "non-constant index");
    const glslang::TConstUnion& u = c->getConstArray()[0];
    return u.getType() == glslang::EbtUint ? static_cast<int>(u.getUConst()) : u.getIConst();
  }

  // The slots of each element when `type` is indexed: elements of an array, columns of a matrix,
  // components of a vector.
  std::uint32_t element_slots(const TType& type, const TIntermNode* at) {
    return slots_of(TType(type, 0), at);
  }
  int element_count(const TType& type) {
    if (type.isArray()) return array_size(type);
    if (type.isMatrix()) return type.getMatrixCols();
    return type.getVectorSize();
  }

  // The member of an interface block that node names, where it names one: its own variable,
  // named as GL names it ("gl_Position" of the built-in gl_PerVertex, "Block.member" of a block
  // with an instance name).
  std::optional<Place> block_member(const TIntermTyped* node) {
    const TIntermBinary* b = node->getAsBinaryNode();
    if (b == nullptr || b->getOp() != glslang::EOpIndexDirectStruct) return std::nullopt;
    const TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
    if (s == nullptr || s->getBasicType() != glslang::EbtBlock) return std::nullopt;
    const auto storage = interface_storage(s->getQualifier().storage);
    if (!storage) return std::nullopt;
    const TType& member = b->getType();
    std::string name = member.getFieldName().c_str();
    if (!std::string(s->getName().c_str()).starts_with("anon@"))
      name = std::string(s->getType().getTypeName().c_str()) + "." + name;
    const Slots& slots = interface_variable(*storage, name, member, b);
    return whole(slots, member, b);
  }

  Place place(const TIntermTyped* node) {
    if (std::optional<Place> p = block_member(node)) return *p;
    if (const TIntermSymbol* s = node->getAsSymbolNode()) {
      const Slots& slots = variable(s);
      Place p;
      p.storage = slots.storage;
      p.base = slots.base;
      p.extent = slots.count;
      for (std::uint32_t k = 0; k < slots.count; ++k) p.components.push_back(k);
      scalars_of(s->getType(), s, p.types);
      return p;
    }
    const TIntermBinary* b = node->getAsBinaryNode();
    Place p = place(b->getLeft());
    const TType& base = b->getLeft()->getType();
    const auto take = [&](std::uint32_t first, std::uint32_t n) {
      p.components = std::vector<std::uint32_t>(p.components.begin() + first,
                                                p.components.begin() + first + n);
      p.types = std::vector<Scalar>(p.types.begin() + first, p.types.begin() + first + n);
    };
    switch (b->getOp()) {
      case glslang::EOpIndexDirect: {
        const std::uint32_t n = element_slots(base, b);
        const int i = std::clamp(constant_int(b->getRight()), 0, element_count(base) - 1);
        take(static_cast<std::uint32_t>(i) * n, n);
        return p;
      }
      case glslang::EOpIndexDirectStruct: {
        const int member = constant_int(b->getRight());
        take(member_offset(base, member, b), slots_of(b->getType(), b));
        return p;
      }
      case glslang::EOpVectorSwizzle: {
        std::vector<std::uint32_t> components;
        std::vector<Scalar> types;
        for (TIntermNode* k : b->getRight()->getAsAggregate()->getSequence()) {
          const int i = constant_int(k->getAsTyped());
          components.push_back(p.components[static_cast<std::size_t>(i)]);
          types.push_back(p.types[static_cast<std::size_t>(i)]);
        }
        p.components = std::move(components);
        p.types = std::move(types);
        return p;
      }
      case glslang::EOpIndexIndirect: {
        // The element at the index (clamped to the array) is the first element's components
        // moved by index × its slots; the components must be evenly spaced for that.
        const std::uint32_t n = element_slots(base, b);
        for (std::size_t k = 0; k < p.components.size(); ++k)
          if (p.components[k] != p.components[0] + k) unsupported(b, "indexing a swizzle");
        const Value index =
            b_.op(Op::kIMin, Scalar::kInt,
                  b_.op(Op::kIMax, Scalar::kInt, index_value(b->getRight()), b_.constant(0)),
                  b_.constant(element_count(base) - 1));
        Value offset =
            b_.op(Op::kIMul, Scalar::kInt, index, b_.constant(static_cast<std::int32_t>(n)));
        if (p.offset) offset = b_.op(Op::kIAdd, Scalar::kInt, *p.offset, offset);
        p.offset = offset;
        take(0, n);
        return p;
      }
      default:
        unsupported(node, "assignment to this expression");
    }
  }

  Value index_value(const TIntermTyped* node) {
    const Value v = value(node)[0];
    return b_.type_of(v) == Scalar::kUint ? b_.op(Op::kBitcast, Scalar::kInt, v) : v;
  }

  Values load(const Place& p) {
    Values out;
    for (std::size_t k = 0; k < p.components.size(); ++k) {
      const std::uint32_t slot = p.base + p.components[k];
      out.push_back(p.offset ? b_.load_indexed(p.storage, slot, p.extent - p.components[k],
                                               *p.offset, p.types[k])
                             : b_.load(p.storage, slot, p.types[k]));
    }
    return out;
  }

  void store(const Place& p, const Values& v) {
    for (std::size_t k = 0; k < p.components.size(); ++k) {
      const std::uint32_t slot = p.base + p.components[k];
      const Value x = convert(v[k], p.types[k]);
      if (p.offset)
        b_.store_indexed(p.storage, slot, p.extent - p.components[k], *p.offset, p.types[k], x);
      else
        b_.store(p.storage, slot, p.types[k], x);
    }
  }

  // --- conversions -----------------------------------------------------------------------------

  Value convert(Value v, Scalar to) {
    const Scalar from = b_.type_of(v);
    if (from == to) return v;
    switch (to) {
      case Scalar::kFloat:
        if (from == Scalar::kBool)
          return b_.op(Op::kSelect, to, v, b_.constant(1.0f), b_.constant(0.0f));
        return b_.op(from == Scalar::kInt ? Op::kIToF : Op::kUToF, to, v);
      case Scalar::kInt:
      case Scalar::kUint:
        if (from == Scalar::kFloat) return b_.op(to == Scalar::kInt ? Op::kFToI : Op::kFToU, to, v);
        return b_.op(Op::kBitcast, to, v);  // int ↔ uint, and bool's 0 or 1
      case Scalar::kBool:
        if (from == Scalar::kFloat) return b_.op(Op::kFNe, to, v, b_.constant(0.0f));
        return b_.op(Op::kINe, to, v, b_.constant(Scalar::kInt, 0));
    }
    return v;
  }

  // --- expressions -----------------------------------------------------------------------------

  Values value(const TIntermTyped* node) {
    if (const TIntermConstantUnion* c = node->getAsConstantUnion()) return constant(*c);
    if (is_place(node)) return load(place(node));
    if (const TIntermSymbol* s = node->getAsSymbolNode()) {
      if (!s->getConstArray().empty()) return constant_array(s->getConstArray(), s->getType(), s);
      unsupported(s, "constant without a value");
    }
    if (const TIntermBinary* b = node->getAsBinaryNode()) return binary(b);
    if (const TIntermUnary* u = node->getAsUnaryNode()) return unary(u);
    if (const TIntermAggregate* a = node->getAsAggregate()) return aggregate(a);
    if (const TIntermSelection* s = node->getAsSelectionNode()) return ternary(s);
    unsupported(node, "expression");
  }

  Values constant(const TIntermConstantUnion& c) {
    return constant_array(c.getConstArray(), c.getType(), &c);
  }

  Values constant_array(const glslang::TConstUnionArray& array, const TType& type,
                        const TIntermNode* at) {
    std::vector<Scalar> types;
    scalars_of(type, at, types);
    Values out;
    for (int k = 0; k < array.size(); ++k) {
      const glslang::TConstUnion& u = array[k];
      switch (u.getType()) {
        case glslang::EbtFloat:
        case glslang::EbtDouble:
          out.push_back(b_.constant(static_cast<float>(u.getDConst())));
          break;
        case glslang::EbtInt:
          out.push_back(b_.constant(static_cast<std::int32_t>(u.getIConst())));
          break;
        case glslang::EbtUint:
          out.push_back(b_.constant(Scalar::kUint, u.getUConst()));
          break;
        case glslang::EbtBool:
          out.push_back(b_.constant(u.getBConst()));
          break;
        default:
          unsupported(at, "constant type");
      }
      if (static_cast<std::size_t>(k) < types.size())
        out.back() = convert(out.back(), types[static_cast<std::size_t>(k)]);
    }
    return out;
  }

  // Op for a scalar type from its float, int and uint forms.
  static Op typed(Scalar t, Op f, Op i, Op u) {
    return t == Scalar::kFloat ? f : t == Scalar::kUint ? u : i;
  }

  // a op b component by component, a scalar operand applied to every component of the other.
  Values componentwise(Op op, Scalar type, const Values& a, const Values& b) {
    const std::size_t n = std::max(a.size(), b.size());
    Values out;
    for (std::size_t k = 0; k < n; ++k)
      out.push_back(b_.op(op, type, a[a.size() == 1 ? 0 : k], b[b.size() == 1 ? 0 : k]));
    return out;
  }
  Values componentwise(Op op, Scalar type, const Values& a) {
    Values out;
    for (Value v : a) out.push_back(b_.op(op, type, v));
    return out;
  }

  Value sum_of_products(const Values& a, const Values& b) {
    Value s = b_.op(Op::kFMul, Scalar::kFloat, a[0], b[0]);
    for (std::size_t k = 1; k < a.size(); ++k)
      s = b_.op(Op::kFAdd, Scalar::kFloat, s, b_.op(Op::kFMul, Scalar::kFloat, a[k], b[k]));
    return s;
  }

  Values column(const Values& m, int rows, int c) {
    return Values(m.begin() + c * rows, m.begin() + (c + 1) * rows);
  }
  Values row(const Values& m, int rows, int columns, int r) {
    Values out;
    for (int c = 0; c < columns; ++c) out.push_back(m[static_cast<std::size_t>(c * rows + r)]);
    return out;
  }

  Values matrix_times_vector(const Values& m, int rows, int columns, const Values& v) {
    Values out;
    for (int r = 0; r < rows; ++r) out.push_back(sum_of_products(row(m, rows, columns, r), v));
    return out;
  }
  Values vector_times_matrix(const Values& v, const Values& m, int rows, int columns) {
    Values out;
    for (int c = 0; c < columns; ++c) out.push_back(sum_of_products(v, column(m, rows, c)));
    return out;
  }

  // The operation an arithmetic or comparison operator performs on scalars of `type`.
  static std::optional<Op> scalar_op(TOperator op, Scalar type) {
    switch (op) {
      case glslang::EOpAdd:
      case glslang::EOpAddAssign:
        return typed(type, Op::kFAdd, Op::kIAdd, Op::kIAdd);
      case glslang::EOpSub:
      case glslang::EOpSubAssign:
        return typed(type, Op::kFSub, Op::kISub, Op::kISub);
      case glslang::EOpMul:
      case glslang::EOpMulAssign:
      case glslang::EOpVectorTimesScalar:
      case glslang::EOpVectorTimesScalarAssign:
      case glslang::EOpMatrixTimesScalar:
      case glslang::EOpMatrixTimesScalarAssign:
        return typed(type, Op::kFMul, Op::kIMul, Op::kIMul);
      case glslang::EOpDiv:
      case glslang::EOpDivAssign:
        return typed(type, Op::kFDiv, Op::kIDiv, Op::kUDiv);
      case glslang::EOpMod:
      case glslang::EOpModAssign:
        return typed(type, Op::kFMod, Op::kIMod, Op::kUMod);
      case glslang::EOpLeftShift:
      case glslang::EOpLeftShiftAssign:
        return Op::kShl;
      case glslang::EOpRightShift:
      case glslang::EOpRightShiftAssign:
        return type == Scalar::kUint ? Op::kShrU : Op::kShrS;
      case glslang::EOpAnd:
      case glslang::EOpAndAssign:
        return Op::kAnd;
      case glslang::EOpInclusiveOr:
      case glslang::EOpInclusiveOrAssign:
        return Op::kOr;
      case glslang::EOpExclusiveOr:
      case glslang::EOpExclusiveOrAssign:
      case glslang::EOpLogicalXor:
        return Op::kXor;
      case glslang::EOpLessThan:
        return typed(type, Op::kFLt, Op::kILt, Op::kULt);
      case glslang::EOpGreaterThan:
        return typed(type, Op::kFGt, Op::kIGt, Op::kUGt);
      case glslang::EOpLessThanEqual:
        return typed(type, Op::kFLe, Op::kILe, Op::kULe);
      case glslang::EOpGreaterThanEqual:
        return typed(type, Op::kFGe, Op::kIGe, Op::kUGe);
      case glslang::EOpVectorEqual:
      case glslang::EOpEqual:
        return typed(type, Op::kFEq, Op::kIEq, Op::kIEq);
      case glslang::EOpVectorNotEqual:
      case glslang::EOpNotEqual:
        return typed(type, Op::kFNe, Op::kINe, Op::kINe);
      case glslang::EOpMin:
        return typed(type, Op::kFMin, Op::kIMin, Op::kUMin);
      case glslang::EOpMax:
        return typed(type, Op::kFMax, Op::kIMax, Op::kUMax);
      case glslang::EOpPow:
        return Op::kFPow;
      case glslang::EOpAtan:
        return Op::kFAtan2;
      default:
        return std::nullopt;
    }
  }

  // The result of a binary operator on values a and b of types ta and tb.
  Values arithmetic(TOperator op, const TIntermNode* at, const TType& ta, const Values& a,
                    const TType& tb, const Values& b) {
    const Scalar type = b_.type_of(a[0]);
    switch (op) {
      case glslang::EOpMatrixTimesVector:
        return matrix_times_vector(a, ta.getMatrixRows(), ta.getMatrixCols(), b);
      case glslang::EOpVectorTimesMatrix:
      case glslang::EOpVectorTimesMatrixAssign:
        return vector_times_matrix(a, b, tb.getMatrixRows(), tb.getMatrixCols());
      case glslang::EOpMatrixTimesMatrix:
      case glslang::EOpMatrixTimesMatrixAssign: {
        Values out;
        for (int c = 0; c < tb.getMatrixCols(); ++c) {
          const Values col = matrix_times_vector(a, ta.getMatrixRows(), ta.getMatrixCols(),
                                                 column(b, tb.getMatrixRows(), c));
          out.insert(out.end(), col.begin(), col.end());
        }
        return out;
      }
      case glslang::EOpEqual:
      case glslang::EOpNotEqual: {
        // Whole values: true where every component is equal.
        Value all = b_.constant(true);
        for (std::size_t k = 0; k < a.size(); ++k)
          all = b_.op(Op::kAnd, Scalar::kBool, all,
                      b_.op(b_.type_of(a[k]) == Scalar::kFloat ? Op::kFEq : Op::kIEq, Scalar::kBool,
                            a[k], b[k]));
        return {op == glslang::EOpEqual ? all : b_.op(Op::kBNot, Scalar::kBool, all)};
      }
      default:
        break;
    }
    const std::optional<Op> s = scalar_op(op, type);
    if (!s) unsupported(at, "operator " + std::to_string(static_cast<int>(op)));
    const bool compares = *s >= Op::kFEq && *s <= Op::kUGe;
    return componentwise(*s, compares ? Scalar::kBool : type, a, b);
  }

  Values binary(const TIntermBinary* b) {
    const TOperator op = b->getOp();
    switch (op) {
      case glslang::EOpAssign: {
        const Values v = value(b->getRight());
        store(place(b->getLeft()), v);
        return v;
      }
      case glslang::EOpAddAssign:
      case glslang::EOpSubAssign:
      case glslang::EOpMulAssign:
      case glslang::EOpVectorTimesScalarAssign:
      case glslang::EOpMatrixTimesScalarAssign:
      case glslang::EOpVectorTimesMatrixAssign:
      case glslang::EOpMatrixTimesMatrixAssign:
      case glslang::EOpDivAssign:
      case glslang::EOpModAssign:
      case glslang::EOpAndAssign:
      case glslang::EOpInclusiveOrAssign:
      case glslang::EOpExclusiveOrAssign:
      case glslang::EOpLeftShiftAssign:
      case glslang::EOpRightShiftAssign: {
        const Values rhs = value(b->getRight());
        const Place p = place(b->getLeft());
        const Values v =
            arithmetic(op, b, b->getLeft()->getType(), load(p), b->getRight()->getType(), rhs);
        store(p, v);
        return v;
      }
      case glslang::EOpIndexDirect:
      case glslang::EOpIndexIndirect:
      case glslang::EOpIndexDirectStruct:
      case glslang::EOpVectorSwizzle:
        return select_part(b);
      case glslang::EOpLogicalAnd:
      case glslang::EOpLogicalOr:
        return logical(b);
      case glslang::EOpComma:
        value(b->getLeft());
        return value(b->getRight());
      default:
        return arithmetic(op, b, b->getLeft()->getType(), value(b->getLeft()),
                          b->getRight()->getType(), value(b->getRight()));
    }
  }

  // A part of a value that is no variable (an index into a constant array, a swizzle of a sum).
  Values select_part(const TIntermBinary* b) {
    const Values whole = value(b->getLeft());
    const TType& base = b->getLeft()->getType();
    switch (b->getOp()) {
      case glslang::EOpIndexDirect: {
        const std::uint32_t n = element_slots(base, b);
        const auto i = static_cast<std::uint32_t>(
            std::clamp(constant_int(b->getRight()), 0, element_count(base) - 1));
        return Values(whole.begin() + i * n, whole.begin() + (i + 1) * n);
      }
      case glslang::EOpIndexDirectStruct: {
        const std::uint32_t first = member_offset(base, constant_int(b->getRight()), b);
        return Values(whole.begin() + first, whole.begin() + first + slots_of(b->getType(), b));
      }
      case glslang::EOpVectorSwizzle: {
        Values out;
        for (TIntermNode* k : b->getRight()->getAsAggregate()->getSequence())
          out.push_back(whole[static_cast<std::size_t>(constant_int(k->getAsTyped()))]);
        return out;
      }
      default: {
        // A dynamic index: each component chosen among the elements, the last where out of range.
        const std::uint32_t n = element_slots(base, b);
        const Value index = index_value(b->getRight());
        Values out(whole.begin() + (element_count(base) - 1) * n,
                   whole.begin() + element_count(base) * n);
        for (int e = element_count(base) - 2; e >= 0; --e) {
          const Value here = b_.op(Op::kILe, Scalar::kBool, index, b_.constant(e));
          for (std::uint32_t k = 0; k < n; ++k)
            out[k] = b_.op(Op::kSelect, b_.type_of(out[k]), here, whole[e * n + k], out[k]);
        }
        return out;
      }
    }
  }

  // Whether evaluating node can change anything (so that it may be evaluated when its value is
  // not needed, or not at all).
  static bool pure(const TIntermNode* node) {
    if (node == nullptr) return true;
    if (node->getAsConstantUnion() != nullptr || node->getAsSymbolNode() != nullptr) return true;
    if (const TIntermBinary* b = node->getAsBinaryNode()) {
      const TOperator op = b->getOp();
      if (op == glslang::EOpAssign ||
          (op >= glslang::EOpAddAssign && op <= glslang::EOpRightShiftAssign))
        return false;
      return pure(b->getLeft()) && pure(b->getRight());
    }
    if (const TIntermUnary* u = node->getAsUnaryNode()) {
      const TOperator op = u->getOp();
      if (op >= glslang::EOpPostIncrement && op <= glslang::EOpPreDecrement) return false;
      return pure(u->getOperand());
    }
    if (const TIntermAggregate* a = node->getAsAggregate()) {
      if (a->getOp() == glslang::EOpFunctionCall) return false;
      for (const TIntermNode* n : a->getSequence())
        if (!pure(n)) return false;
      return true;
    }
    if (const TIntermSelection* s = node->getAsSelectionNode())
      return pure(s->getCondition()) && pure(s->getTrueBlock()) && pure(s->getFalseBlock());
    return false;
  }

  // && and ||: the right operand evaluated only where the left one does not decide, unless
  // evaluating it changes nothing.
  Values logical(const TIntermBinary* b) {
    const bool is_and = b->getOp() == glslang::EOpLogicalAnd;
    const Value left = value(b->getLeft())[0];
    if (pure(b->getRight())) {
      const Value right = value(b->getRight())[0];
      return {b_.op(is_and ? Op::kAnd : Op::kOr, Scalar::kBool, left, right)};
    }
    const std::uint32_t t = b_.allocate(Storage::kLocal, 1);
    b_.store(Storage::kLocal, t, Scalar::kBool, left);
    b_.control(Op::kIf, is_and ? left : b_.op(Op::kBNot, Scalar::kBool, left));
    b_.store(Storage::kLocal, t, Scalar::kBool, value(b->getRight())[0]);
    b_.control(Op::kEndIf);
    return {b_.load(Storage::kLocal, t, Scalar::kBool)};
  }

  Values ternary(const TIntermSelection* s) {
    const Value c = value(s->getCondition())[0];
    const TIntermTyped* yes = s->getTrueBlock()->getAsTyped();
    const TIntermTyped* no = s->getFalseBlock()->getAsTyped();
    if (pure(yes) && pure(no)) {
      const Values a = value(yes), b = value(no);
      Values out;
      for (std::size_t k = 0; k < a.size(); ++k)
        out.push_back(b_.op(Op::kSelect, b_.type_of(a[k]), c, a[k], b[k]));
      return out;
    }
    std::vector<Scalar> types;
    scalars_of(s->getType(), s, types);
    const std::uint32_t t = b_.allocate(Storage::kLocal, static_cast<std::uint32_t>(types.size()));
    const auto assign = [&](const TIntermTyped* e) {
      const Values v = value(e);
      for (std::uint32_t k = 0; k < v.size(); ++k)
        b_.store(Storage::kLocal, t + k, types[k], convert(v[k], types[k]));
    };
    b_.control(Op::kIf, c);
    assign(yes);
    b_.control(Op::kElse);
    assign(no);
    b_.control(Op::kEndIf);
    Values out;
    for (std::uint32_t k = 0; k < types.size(); ++k)
      out.push_back(b_.load(Storage::kLocal, t + k, types[k]));
    return out;
  }

  Values unary(const TIntermUnary* u) {
    const TOperator op = u->getOp();
    if (op >= glslang::EOpPostIncrement && op <= glslang::EOpPreDecrement) {
      const Place p = place(u->getOperand());
      const Values old = load(p);
      const Scalar t = b_.type_of(old[0]);
      const Value one = t == Scalar::kFloat ? b_.constant(1.0f) : b_.constant(Scalar::kInt, 1);
      const bool up = op == glslang::EOpPostIncrement || op == glslang::EOpPreIncrement;
      const Values now = componentwise(
          t == Scalar::kFloat ? (up ? Op::kFAdd : Op::kFSub) : (up ? Op::kIAdd : Op::kISub), t, old,
          {one});
      store(p, now);
      return op == glslang::EOpPostIncrement || op == glslang::EOpPostDecrement ? old : now;
    }
    const Values a = value(u->getOperand());
    const Scalar t = b_.type_of(a[0]);
    const auto to = [&](Scalar s) {
      Values out;
      for (Value v : a) out.push_back(convert(v, s));
      return out;
    };
    const auto f = [&](Op o) { return componentwise(o, Scalar::kFloat, a); };
    switch (op) {
      case glslang::EOpNegative:
        return componentwise(t == Scalar::kFloat ? Op::kFNeg : Op::kINeg, t, a);
      case glslang::EOpLogicalNot:
      case glslang::EOpVectorLogicalNot:
        return componentwise(Op::kBNot, Scalar::kBool, a);
      case glslang::EOpBitwiseNot:
        return componentwise(Op::kNot, t, a);
      case glslang::EOpConvIntToFloat:
      case glslang::EOpConvUintToFloat:
      case glslang::EOpConvBoolToFloat:
        return to(Scalar::kFloat);
      case glslang::EOpConvFloatToInt:
      case glslang::EOpConvUintToInt:
      case glslang::EOpConvBoolToInt:
        return to(Scalar::kInt);
      case glslang::EOpConvFloatToUint:
      case glslang::EOpConvIntToUint:
      case glslang::EOpConvBoolToUint:
        return to(Scalar::kUint);
      case glslang::EOpConvFloatToBool:
      case glslang::EOpConvIntToBool:
      case glslang::EOpConvUintToBool:
        return to(Scalar::kBool);
      case glslang::EOpRadians:
        return componentwise(Op::kFMul, Scalar::kFloat, a,
                             {b_.constant(std::numbers::pi_v<float> / 180)});
      case glslang::EOpDegrees:
        return componentwise(Op::kFMul, Scalar::kFloat, a,
                             {b_.constant(180 / std::numbers::pi_v<float>)});
      case glslang::EOpSin:
        return f(Op::kFSin);
      case glslang::EOpCos:
        return f(Op::kFCos);
      case glslang::EOpTan:
        return f(Op::kFTan);
      case glslang::EOpAsin:
        return f(Op::kFAsin);
      case glslang::EOpAcos:
        return f(Op::kFAcos);
      case glslang::EOpAtan:
        return f(Op::kFAtan);
      case glslang::EOpSinh:
        return f(Op::kFSinh);
      case glslang::EOpCosh:
        return f(Op::kFCosh);
      case glslang::EOpTanh:
        return f(Op::kFTanh);
      case glslang::EOpAsinh:
        return f(Op::kFAsinh);
      case glslang::EOpAcosh:
        return f(Op::kFAcosh);
      case glslang::EOpAtanh:
        return f(Op::kFAtanh);
      case glslang::EOpExp:
        return f(Op::kFExp);
      case glslang::EOpLog:
        return f(Op::kFLog);
      case glslang::EOpExp2:
        return f(Op::kFExp2);
      case glslang::EOpLog2:
        return f(Op::kFLog2);
      case glslang::EOpSqrt:
        return f(Op::kFSqrt);
      case glslang::EOpInverseSqrt:
        return f(Op::kFInverseSqrt);
      case glslang::EOpFloor:
        return f(Op::kFFloor);
      case glslang::EOpCeil:
        return f(Op::kFCeil);
      case glslang::EOpTrunc:
        return f(Op::kFTrunc);
      case glslang::EOpRound:
        return f(Op::kFRound);
      case glslang::EOpRoundEven:
        return f(Op::kFRoundEven);
      case glslang::EOpFract:
        return f(Op::kFFract);
      case glslang::EOpIsNan:
        return componentwise(Op::kFIsNan, Scalar::kBool, a);
      case glslang::EOpIsInf:
        return componentwise(Op::kFIsInf, Scalar::kBool, a);
      case glslang::EOpAbs:
        return componentwise(t == Scalar::kFloat ? Op::kFAbs : Op::kIAbs, t, a);
      case glslang::EOpSign:
        return componentwise(t == Scalar::kFloat ? Op::kFSign : Op::kISign, t, a);
      case glslang::EOpFloatBitsToInt:
        return componentwise(Op::kBitcast, Scalar::kInt, a);
      case glslang::EOpFloatBitsToUint:
        return componentwise(Op::kBitcast, Scalar::kUint, a);
      case glslang::EOpIntBitsToFloat:
      case glslang::EOpUintBitsToFloat:
        return componentwise(Op::kBitcast, Scalar::kFloat, a);
      case glslang::EOpLength:
        return {length(a)};
      case glslang::EOpNormalize:
        return normalize(a);
      case glslang::EOpAny:
      case glslang::EOpAll: {
        Value r = a[0];
        for (std::size_t k = 1; k < a.size(); ++k)
          r = b_.op(op == glslang::EOpAny ? Op::kOr : Op::kAnd, Scalar::kBool, r, a[k]);
        return {r};
      }
      case glslang::EOpTranspose: {
        const TType& m = u->getOperand()->getType();
        Values out;
        for (int r = 0; r < m.getMatrixRows(); ++r) {
          const Values rw = row(a, m.getMatrixRows(), m.getMatrixCols(), r);
          out.insert(out.end(), rw.begin(), rw.end());
        }
        return out;
      }
      case glslang::EOpDPdx:
      case glslang::EOpDPdxCoarse:
      case glslang::EOpDPdxFine:
        return derivative(Op::kDerivX, a);
      case glslang::EOpDPdy:
      case glslang::EOpDPdyCoarse:
      case glslang::EOpDPdyFine:
        return derivative(Op::kDerivY, a);
      case glslang::EOpFwidth:
      case glslang::EOpFwidthCoarse:
      case glslang::EOpFwidthFine: {
        const Values dx = derivative(Op::kDerivX, a), dy = derivative(Op::kDerivY, a);
        Values out;
        for (std::size_t k = 0; k < a.size(); ++k)
          out.push_back(fadd(b_.op(Op::kFAbs, Scalar::kFloat, dx[k]),
                             b_.op(Op::kFAbs, Scalar::kFloat, dy[k])));
        return out;
      }
      case glslang::EOpDeterminant:
        return {determinant(a, u->getOperand()->getType().getMatrixCols())};
      case glslang::EOpMatrixInverse:
        return inverse(a, u->getOperand()->getType().getMatrixCols());
      default:
        unsupported(u, "built-in function or operator " + std::to_string(static_cast<int>(op)));
    }
  }

  Values derivative(Op op, const Values& a) {
    shader_.derivatives = true;
    return componentwise(op, Scalar::kFloat, a);
  }

  // texture, textureProj, textureLod, textureProjLod, textureGrad (and GLSL 1.10's names for
  // them, which glslang gives the same operators): the coordinates, divided by q for the
  // projective forms, with their derivatives for the implicit level of detail.
  Values texture_lookup(const TIntermAggregate* a, const std::vector<Values>& args) {
    const TOperator op = a->getOp();
    const TType& sampler_type = a->getSequence()[0]->getAsTyped()->getType();
    Lookup l;
    l.sampler = sampler_kind(sampler_type);
    switch (l.sampler) {
      case SamplerKind::k1D:
      case SamplerKind::k1DShadow:
        l.coordinates = 1;
        break;
      case SamplerKind::k2D:
      case SamplerKind::k2DShadow:
        l.coordinates = 2;
        break;
      case SamplerKind::k3D:
      case SamplerKind::kCube:
        l.coordinates = 3;
        break;
      default:
        unsupported(a, "lookups in this sampler type");
    }
    l.shadow = l.sampler == SamplerKind::k1DShadow || l.sampler == SamplerKind::k2DShadow;
    const bool projective = op == glslang::EOpTextureProj || op == glslang::EOpTextureProjLod;
    l.explicit_lod = op == glslang::EOpTextureLod || op == glslang::EOpTextureProjLod;
    const bool grad = op == glslang::EOpTextureGrad;
    Values coords = args[1];
    // A projective lookup divides by the last component; a shadow lookup's reference is the
    // third (s, t or s, unused, r).
    if (projective) {
      const Value q = coords.back();
      for (Value& c : coords) c = b_.op(Op::kFDiv, Scalar::kFloat, c, q);
    }
    for (int k = 0; k < l.coordinates; ++k)
      l.coords[static_cast<std::size_t>(k)] = coords[static_cast<std::size_t>(k)];
    if (l.shadow) l.reference = coords[2];
    if (grad) {
      for (int k = 0; k < l.coordinates; ++k) {
        l.ddx[static_cast<std::size_t>(k)] = args[2][static_cast<std::size_t>(k)];
        l.ddy[static_cast<std::size_t>(k)] = args[3][static_cast<std::size_t>(k)];
      }
      l.lod = b_.constant(0.0f);
    } else if (l.explicit_lod) {
      l.lod = args[2][0];
    } else {
      for (int k = 0; k < l.coordinates; ++k) {
        const Value c = l.coords[static_cast<std::size_t>(k)];
        l.ddx[static_cast<std::size_t>(k)] = derivative(Op::kDerivX, {c})[0];
        l.ddy[static_cast<std::size_t>(k)] = derivative(Op::kDerivY, {c})[0];
      }
      l.lod = args.size() > 2 ? args[2][0] : b_.constant(0.0f);
    }
    const Value first = b_.sample(l, args[0][0]);
    const std::uint32_t n = slots_of(a->getType(), a);
    Values out;
    for (std::uint32_t k = 0; k < n; ++k) out.push_back(first + k);
    return out;
  }

  Value length(const Values& a) { return b_.op(Op::kFSqrt, Scalar::kFloat, sum_of_products(a, a)); }
  Values normalize(const Values& a) {
    const Value inv = b_.op(Op::kFDiv, Scalar::kFloat, b_.constant(1.0f), length(a));
    return componentwise(Op::kFMul, Scalar::kFloat, a, {inv});
  }

  Value fmul(Value a, Value b) { return b_.op(Op::kFMul, Scalar::kFloat, a, b); }
  Value fsub(Value a, Value b) { return b_.op(Op::kFSub, Scalar::kFloat, a, b); }
  Value fadd(Value a, Value b) { return b_.op(Op::kFAdd, Scalar::kFloat, a, b); }

  // The determinant of the n × n matrix m (columns), by cofactor expansion along the first
  // column.
  Value determinant(const Values& m, int n) {
    const auto at = [&](int c, int r) { return m[static_cast<std::size_t>(c * n + r)]; };
    if (n == 2) return fsub(fmul(at(0, 0), at(1, 1)), fmul(at(1, 0), at(0, 1)));
    Value det = b_.constant(0.0f);
    for (int r = 0; r < n; ++r) {
      const Value cofactor = minor_determinant(m, n, 0, r);
      const Value term = fmul(at(0, r), cofactor);
      det = r % 2 == 0 ? fadd(det, term) : fsub(det, term);
    }
    return det;
  }
  // The determinant of m without column c and row r.
  Value minor_determinant(const Values& m, int n, int c, int r) {
    Values sub;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (j != c && i != r) sub.push_back(m[static_cast<std::size_t>(j * n + i)]);
    return determinant(sub, n - 1);
  }
  // The inverse by the adjugate: entry (c, r) is the cofactor of (r, c) over the determinant.
  Values inverse(const Values& m, int n) {
    const Value inv_det = b_.op(Op::kFDiv, Scalar::kFloat, b_.constant(1.0f), determinant(m, n));
    Values out;
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < n; ++r) {
        Value cof = n == 1 ? b_.constant(1.0f) : minor_determinant(m, n, r, c);
        if ((r + c) % 2 == 1) cof = b_.op(Op::kFNeg, Scalar::kFloat, cof);
        out.push_back(fmul(cof, inv_det));
      }
    return out;
  }

  Values aggregate(const TIntermAggregate* a) {
    const TOperator op = a->getOp();
    if (op == glslang::EOpFunctionCall) {
      const auto found = functions_.find(a->getName().c_str());
      if (found == functions_.end()) unsupported(a, "function without a body");
      return call(found->second, a);
    }
    if (op >= glslang::EOpConstructGuardStart && op <= glslang::EOpConstructGuardEnd)
      return construct(a);
    if (op == glslang::EOpSequence || op == glslang::EOpScope) {
      statement(a);
      return {};
    }
    std::vector<Values> args;
    for (const TIntermNode* n : a->getSequence()) {
      if (n->getAsTyped() == nullptr) unsupported(a, "argument");
      args.push_back(value(n->getAsTyped()));
    }
    // Scalars applied to every component of the result, as min(v, 0.0) and mix(a, b, 0.5) are.
    std::size_t width = 1;
    for (const Values& v : args) width = std::max(width, v.size());
    const auto arg = [&](std::size_t i, std::size_t k) {
      return args[i][args[i].size() == 1 ? 0 : k];
    };
    const Scalar t = args.empty() ? Scalar::kFloat : b_.type_of(args[0][0]);
    const auto each = [&](auto fn) {
      Values out;
      for (std::size_t k = 0; k < width; ++k) out.push_back(fn(k));
      return out;
    };
    switch (op) {
      case glslang::EOpTexture:
      case glslang::EOpTextureProj:
      case glslang::EOpTextureLod:
      case glslang::EOpTextureProjLod:
      case glslang::EOpTextureGrad:
        return texture_lookup(a, args);
      case glslang::EOpFtransform: {
        const Values m = load(named_place(Storage::kUniform, "gl_ModelViewProjectionMatrix", 4, 4));
        const Values v = load(named_place(Storage::kInput, "gl_Vertex", 4, 1));
        return matrix_times_vector(m, 4, 4, v);
      }
      case glslang::EOpClamp: {
        const Op lo = typed(t, Op::kFMax, Op::kIMax, Op::kUMax);
        const Op hi = typed(t, Op::kFMin, Op::kIMin, Op::kUMin);
        return each([&](std::size_t k) {
          return b_.op(hi, t, b_.op(lo, t, arg(0, k), arg(1, k)), arg(2, k));
        });
      }
      case glslang::EOpMix:
        if (b_.type_of(args[2][0]) == Scalar::kBool)
          return each([&](std::size_t k) {
            return b_.op(Op::kSelect, t, arg(2, k), arg(1, k), arg(0, k));
          });
        // x·(1 − a) + y·a, as GLSL defines it.
        return each([&](std::size_t k) {
          return fadd(fmul(arg(0, k), fsub(b_.constant(1.0f), arg(2, k))),
                      fmul(arg(1, k), arg(2, k)));
        });
      case glslang::EOpStep:
        return each([&](std::size_t k) {
          return b_.op(Op::kSelect, Scalar::kFloat,
                       b_.op(Op::kFLt, Scalar::kBool, arg(1, k), arg(0, k)), b_.constant(0.0f),
                       b_.constant(1.0f));
        });
      case glslang::EOpSmoothStep:
        return each([&](std::size_t k) {
          const Value x = b_.op(Op::kFDiv, Scalar::kFloat, fsub(arg(2, k), arg(0, k)),
                                fsub(arg(1, k), arg(0, k)));
          const Value c =
              b_.op(Op::kFMin, Scalar::kFloat,
                    b_.op(Op::kFMax, Scalar::kFloat, x, b_.constant(0.0f)), b_.constant(1.0f));
          return fmul(fmul(c, c), fsub(b_.constant(3.0f), fmul(b_.constant(2.0f), c)));
        });
      case glslang::EOpFma:
        return each([&](std::size_t k) {
          return b_.op(Op::kFFma, Scalar::kFloat, arg(0, k), arg(1, k), arg(2, k));
        });
      case glslang::EOpDot:
        return {sum_of_products(args[0], args[1])};
      case glslang::EOpDistance:
        return {length(componentwise(Op::kFSub, Scalar::kFloat, args[0], args[1]))};
      case glslang::EOpCross: {
        const Values& x = args[0];
        const Values& y = args[1];
        return {fsub(fmul(x[1], y[2]), fmul(y[1], x[2])), fsub(fmul(x[2], y[0]), fmul(y[2], x[0])),
                fsub(fmul(x[0], y[1]), fmul(y[0], x[1]))};
      }
      case glslang::EOpFaceForward: {
        const Value front =
            b_.op(Op::kFLt, Scalar::kBool, sum_of_products(args[2], args[1]), b_.constant(0.0f));
        return each([&](std::size_t k) {
          return b_.op(Op::kSelect, Scalar::kFloat, front, arg(0, k),
                       b_.op(Op::kFNeg, Scalar::kFloat, arg(0, k)));
        });
      }
      case glslang::EOpReflect: {
        // I − 2·dot(N, I)·N
        const Value d = fmul(b_.constant(2.0f), sum_of_products(args[1], args[0]));
        return each([&](std::size_t k) { return fsub(arg(0, k), fmul(d, arg(1, k))); });
      }
      case glslang::EOpRefract: {
        // k = 1 − η²(1 − dot(N, I)²); 0 where k < 0, else η·I − (η·dot(N, I) + √k)·N
        const Value eta = args[2][0];
        const Value d = sum_of_products(args[1], args[0]);
        const Value kk =
            fsub(b_.constant(1.0f), fmul(fmul(eta, eta), fsub(b_.constant(1.0f), fmul(d, d))));
        const Value total = b_.op(Op::kFLt, Scalar::kBool, kk, b_.constant(0.0f));
        const Value s = fadd(fmul(eta, d), b_.op(Op::kFSqrt, Scalar::kFloat, kk));
        return each([&](std::size_t k) {
          return b_.op(Op::kSelect, Scalar::kFloat, total, b_.constant(0.0f),
                       fsub(fmul(eta, arg(0, k)), fmul(s, arg(1, k))));
        });
      }
      case glslang::EOpOuterProduct: {
        Values out;
        for (Value y : args[1])
          for (Value x : args[0]) out.push_back(fmul(x, y));
        return out;
      }
      case glslang::EOpModf: {
        // The whole part to the out parameter, the fraction returned (both with x's sign).
        const Values whole = componentwise(Op::kFTrunc, Scalar::kFloat, args[0]);
        store(place(a->getSequence()[1]->getAsTyped()), whole);
        return componentwise(Op::kFSub, Scalar::kFloat, args[0], whole);
      }
      case glslang::EOpMul:  // matrixCompMult
        return componentwise(Op::kFMul, Scalar::kFloat, args[0], args[1]);
      default:
        break;
    }
    if (args.size() == 2) {
      const std::optional<Op> s = scalar_op(op, t);
      if (s) {
        const bool compares = *s >= Op::kFEq && *s <= Op::kUGe;
        return componentwise(*s, compares ? Scalar::kBool : t, args[0], args[1]);
      }
    }
    unsupported(a, "built-in function " + std::to_string(static_cast<int>(op)));
  }

  Place named_place(Storage storage, const std::string& name, int rows, int columns) {
    const Slots& s =
        columns > 1
            ? interface_variable(storage, name,
                                 TType(glslang::EbtFloat, glslang::EvqTemporary, 0, columns, rows),
                                 nullptr)
            : interface_variable(storage, name,
                                 TType(glslang::EbtFloat, glslang::EvqTemporary, rows), nullptr);
    Place p;
    p.storage = storage;
    p.base = s.base;
    p.extent = s.count;
    for (std::uint32_t k = 0; k < s.count; ++k) {
      p.components.push_back(k);
      p.types.push_back(Scalar::kFloat);
    }
    return p;
  }

  Values construct(const TIntermAggregate* a) {
    const TType& type = a->getType();
    Values in;
    std::vector<const TType*> arg_types;
    for (const TIntermNode* n : a->getSequence()) {
      const Values v = value(n->getAsTyped());
      in.insert(in.end(), v.begin(), v.end());
      arg_types.push_back(&n->getAsTyped()->getType());
    }
    std::vector<Scalar> types;
    scalars_of(type, a, types);
    Values out;
    if (type.isMatrix() && !type.isArray()) {
      const int rows = type.getMatrixRows(), columns = type.getMatrixCols();
      const Value zero = convert(b_.constant(0.0f), types[0]);
      const Value one = convert(b_.constant(1.0f), types[0]);
      if (arg_types.size() == 1 && arg_types[0]->isScalar()) {
        const Value d = convert(in[0], types[0]);
        for (int c = 0; c < columns; ++c)
          for (int r = 0; r < rows; ++r) out.push_back(r == c ? d : zero);
        return out;
      }
      if (arg_types.size() == 1 && arg_types[0]->isMatrix()) {
        const int from_rows = arg_types[0]->getMatrixRows(),
                  from_columns = arg_types[0]->getMatrixCols();
        for (int c = 0; c < columns; ++c)
          for (int r = 0; r < rows; ++r)
            out.push_back(c < from_columns && r < from_rows
                              ? convert(in[static_cast<std::size_t>(c * from_rows + r)], types[0])
                              : (r == c ? one : zero));
        return out;
      }
    }
    if (in.size() == 1 && types.size() > 1) {
      out.assign(types.size(), convert(in[0], types[0]));
      return out;
    }
    if (in.size() < types.size()) unsupported(a, "constructor with too few components");
    for (std::size_t k = 0; k < types.size(); ++k) out.push_back(convert(in[k], types[k]));
    return out;
  }

  // --- functions -----------------------------------------------------------------------------

  // Inlines function definition `f` for `call` (null for main).
  Values call(const TIntermAggregate* f, const TIntermAggregate* call) {
    if (depth_ > 64) unsupported(call, "calls nested too deep (recursion?)");
    const glslang::TIntermSequence& parts = f->getSequence();
    const TIntermAggregate* parameters = parts.empty() ? nullptr : parts[0]->getAsAggregate();
    std::vector<const TIntermSymbol*> params;
    if (parameters != nullptr)
      for (const TIntermNode* p : parameters->getSequence()) params.push_back(p->getAsSymbolNode());
    // Arguments left to right: in and inout ones' values, out and inout ones' places.
    std::vector<Values> values(params.size());
    std::vector<std::optional<Place>> outs(params.size());
    for (std::size_t i = 0; i < params.size() && call != nullptr; ++i) {
      const TIntermTyped* arg = call->getSequence()[i]->getAsTyped();
      const glslang::TStorageQualifier q = params[i]->getQualifier().storage;
      if (q == glslang::EvqOut || q == glslang::EvqInOut) {
        outs[i] = place(arg);
        if (q == glslang::EvqInOut) values[i] = load(*outs[i]);
      } else {
        values[i] = value(arg);
      }
    }
    ++depth_;
    scopes_.emplace_back();
    std::vector<Slots> param_slots;
    for (std::size_t i = 0; i < params.size(); ++i) {
      Slots& s = variable(params[i]);
      param_slots.push_back(s);
      if (!values[i].empty()) store(whole(s, params[i]->getType(), params[i]), values[i]);
    }
    std::vector<Scalar> result_types;
    scalars_of(f->getType(), f, result_types);
    const std::uint32_t result =
        b_.allocate(Storage::kLocal, static_cast<std::uint32_t>(result_types.size()));
    // A function that returns only at its end needs no construct of its own: its lanes are the
    // caller's from start to end.
    const TIntermNode* body = parts.size() > 1 ? parts[1] : nullptr;
    const bool straight = returns_only_at_end(body);
    returns_.push_back({result, result_types, straight});
    if (!straight) b_.control(Op::kFunction);
    statement(body);
    if (!straight) b_.control(Op::kEndFunction);
    returns_.pop_back();
    for (std::size_t i = 0; i < params.size(); ++i)
      if (outs[i]) store(*outs[i], load(whole(param_slots[i], params[i]->getType(), params[i])));
    Values out;
    for (std::uint32_t k = 0; k < result_types.size(); ++k)
      out.push_back(b_.load(Storage::kLocal, result + k, result_types[k]));
    scopes_.pop_back();
    --depth_;
    return out;
  }

  // Whether a function body has no return but (perhaps) its last statement.
  static bool returns_only_at_end(const TIntermNode* body) {
    struct Returns : glslang::TIntermTraverser {
      int count = 0;
      bool visitBranch(glslang::TVisit, TIntermBranch* b) override {
        if (b->getFlowOp() == glslang::EOpReturn) ++count;
        return true;
      }
    } returns;
    if (body == nullptr) return true;
    const_cast<TIntermNode*>(body)->traverse(&returns);
    if (returns.count == 0) return true;
    const TIntermAggregate* a = body->getAsAggregate();
    if (returns.count > 1 || a == nullptr || a->getSequence().empty()) return false;
    const TIntermBranch* last = a->getSequence().back()->getAsBranchNode();
    return last != nullptr && last->getFlowOp() == glslang::EOpReturn;
  }

  Place whole(const Slots& s, const TType& type, const TIntermNode* at) {
    Place p;
    p.storage = s.storage;
    p.base = s.base;
    p.extent = s.count;
    for (std::uint32_t k = 0; k < s.count; ++k) p.components.push_back(k);
    scalars_of(type, at, p.types);
    return p;
  }

  // --- statements ----------------------------------------------------------------------------

  void statement(const TIntermNode* node) {
    if (node == nullptr) return;
    if (const TIntermAggregate* a = node->getAsAggregate()) {
      if (a->getOp() == glslang::EOpSequence || a->getOp() == glslang::EOpScope) {
        for (const TIntermNode* n : a->getSequence()) statement(n);
        return;
      }
      if (a->getOp() == glslang::EOpLinkerObjects || a->getOp() == glslang::EOpFunction) return;
    }
    if (const TIntermSelection* s = node->getAsSelectionNode()) {
      if (s->getBasicType() == glslang::EbtVoid) {
        const Value c = value(s->getCondition())[0];
        b_.control(Op::kIf, c);
        statement(s->getTrueBlock());
        if (s->getFalseBlock() != nullptr) {
          b_.control(Op::kElse);
          statement(s->getFalseBlock());
        }
        b_.control(Op::kEndIf);
        return;
      }
    }
    if (const TIntermLoop* l = node->getAsLoopNode()) return loop(l);
    if (const TIntermBranch* b = node->getAsBranchNode()) return branch(b);
    if (const TIntermSwitch* s = node->getAsSwitchNode()) return switch_statement(s);
    if (const TIntermTyped* t = node->getAsTyped()) {
      value(t);
      return;
    }
    unsupported(node, "statement");
  }

  void break_unless(const TIntermTyped* test) {
    const Value c = value(test)[0];
    b_.control(Op::kIf, b_.op(Op::kBNot, Scalar::kBool, c));
    b_.control(Op::kBreak);
    b_.control(Op::kEndIf);
  }

  void loop(const TIntermLoop* l) {
    breakables_.push_back({false, 0});
    b_.control(Op::kLoop);
    if (l->testFirst() && l->getTest() != nullptr) break_unless(l->getTest());
    statement(l->getBody());
    b_.control(Op::kContinueTarget);
    if (l->getTerminal() != nullptr) value(l->getTerminal());
    if (!l->testFirst() && l->getTest() != nullptr) break_unless(l->getTest());
    b_.control(Op::kEndLoop);
    breakables_.pop_back();
  }

  void branch(const TIntermBranch* b) {
    switch (b->getFlowOp()) {
      case glslang::EOpKill:
        shader_.discards = true;
        b_.control(Op::kDiscard);
        return;
      case glslang::EOpBreak:
        b_.control(Op::kBreak);
        return;
      case glslang::EOpContinue:
        branch_continue();
        return;
      case glslang::EOpReturn:
        if (b->getExpression() != nullptr) {
          const Values v = value(b->getExpression());
          const Return& r = returns_.back();
          for (std::uint32_t k = 0; k < r.types.size(); ++k)
            b_.store(Storage::kLocal, r.slot + k, r.types[k], convert(v[k], r.types[k]));
        }
        if (!returns_.back().straight) b_.control(Op::kReturn);
        return;
      default:
        unsupported(b, "branch");
    }
  }

  // switch (x) { case a: … } as a loop that runs once: each case's statements run where some
  // label up to them (this one, or one before it falling through) matched.
  void switch_statement(const TIntermSwitch* s) {
    const Value selector = value(s->getCondition()->getAsTyped())[0];
    const Scalar t = b_.type_of(selector);
    const glslang::TIntermSequence& body = s->getBody()->getSequence();
    // Whether some case label matches, for default.
    Value any = b_.constant(false);
    for (const TIntermNode* n : body)
      if (const TIntermBranch* label = n->getAsBranchNode();
          label != nullptr && label->getFlowOp() == glslang::EOpCase)
        any = b_.op(
            Op::kOr, Scalar::kBool, any,
            b_.op(Op::kIEq, Scalar::kBool, selector, convert(value(label->getExpression())[0], t)));
    const std::uint32_t matched = b_.allocate(Storage::kLocal, 1);
    const std::uint32_t continued = b_.allocate(Storage::kLocal, 1);
    b_.store(Storage::kLocal, matched, Scalar::kBool, b_.constant(false));
    b_.store(Storage::kLocal, continued, Scalar::kBool, b_.constant(false));
    breakables_.push_back({true, continued});
    b_.control(Op::kLoop);
    bool open = false;
    for (const TIntermNode* n : body) {
      const TIntermBranch* label = n->getAsBranchNode();
      if (label != nullptr &&
          (label->getFlowOp() == glslang::EOpCase || label->getFlowOp() == glslang::EOpDefault)) {
        if (open) b_.control(Op::kEndIf);
        const Value here = label->getFlowOp() == glslang::EOpDefault
                               ? b_.op(Op::kBNot, Scalar::kBool, any)
                               : b_.op(Op::kIEq, Scalar::kBool, selector,
                                       convert(value(label->getExpression())[0], t));
        const Value now =
            b_.op(Op::kOr, Scalar::kBool, b_.load(Storage::kLocal, matched, Scalar::kBool), here);
        b_.store(Storage::kLocal, matched, Scalar::kBool, now);
        b_.control(Op::kIf, now);
        open = true;
        continue;
      }
      if (open) statement(n);
    }
    if (open) b_.control(Op::kEndIf);
    b_.control(Op::kBreak);
    b_.control(Op::kContinueTarget);
    b_.control(Op::kEndLoop);
    breakables_.pop_back();
    b_.control(Op::kIf, b_.load(Storage::kLocal, continued, Scalar::kBool));
    branch_continue();
    b_.control(Op::kEndIf);
  }

  // Inside a switch (a loop that runs once), a continue is for the loop around it: the switch
  // notes it and breaks, and continues that loop after it ends.
  void branch_continue() {
    if (!breakables_.empty() && breakables_.back().is_switch) {
      b_.store(Storage::kLocal, breakables_.back().continue_slot, Scalar::kBool, b_.constant(true));
      b_.control(Op::kBreak);
    } else if (!breakables_.empty()) {
      b_.control(Op::kContinue);
    }
  }

  struct Return {
    std::uint32_t slot;
    std::vector<Scalar> types;
    bool straight;  // returns only at its end
  };
  struct Breakable {
    bool is_switch;
    std::uint32_t continue_slot;
  };

  Shader& shader_;
  const glslang::TIntermediate& tree_;
  Builder b_;
  std::map<std::string, const TIntermAggregate*> functions_;
  std::map<std::string, Slots> interface_[4];
  std::vector<std::map<long long, Slots>> scopes_;  // the globals' first, then each call's
  std::vector<Return> returns_;
  std::vector<Breakable> breakables_;
  int depth_ = 0;
};

}  // namespace

std::optional<std::string> lower(const glslang::TIntermediate& tree, Shader& shader) {
  try {
    Lowering(shader, tree).run();
    return std::nullopt;
  } catch (const Unsupported& e) {
    return "ERROR: 0:" + std::to_string(e.line) + ": '" + e.what + "' : not supported by Facet\n";
  }
}

}  // namespace facet::glsl
