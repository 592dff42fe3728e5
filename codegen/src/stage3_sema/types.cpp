#include "stage3_sema/types.hpp"

namespace stc {

TypeTable::TypeTable() {
  auto add = [&](const char* name, TypeKind k, int bits, bool sgn, const char* cpp) {
    Type* t = make(k);
    t->name = name;
    t->cpp = cpp;
    t->bits = bits;
    t->is_signed = sgn;
    t->type_code = name;
    elementary_[name] = t;
    return t;
  };
  bool_ = add("BOOL", TypeKind::Bool, 1, false, "iec::BOOL");
  add("SINT", TypeKind::Int, 8, true, "iec::SINT");
  int_ = add("INT", TypeKind::Int, 16, true, "iec::INT");
  dint_ = add("DINT", TypeKind::Int, 32, true, "iec::DINT");
  lint_ = add("LINT", TypeKind::Int, 64, true, "iec::LINT");
  add("USINT", TypeKind::Int, 8, false, "iec::USINT");
  add("UINT", TypeKind::Int, 16, false, "iec::UINT");
  add("UDINT", TypeKind::Int, 32, false, "iec::UDINT");
  ulint_ = add("ULINT", TypeKind::Int, 64, false, "iec::ULINT");
  add("BYTE", TypeKind::Bits, 8, false, "iec::BYTE");
  add("WORD", TypeKind::Bits, 16, false, "iec::WORD");
  add("DWORD", TypeKind::Bits, 32, false, "iec::DWORD");
  add("LWORD", TypeKind::Bits, 64, false, "iec::LWORD");
  add("REAL", TypeKind::Real, 32, true, "iec::REAL");
  lreal_ = add("LREAL", TypeKind::Real, 64, true, "iec::LREAL");
  time_ = add("TIME", TypeKind::Time, 64, true, "iec::TIME");
  date_ = add("DATE", TypeKind::Date, 64, false, "iec::DATE");
  tod_ = add("TOD", TypeKind::Tod, 64, false, "iec::TOD");
  dt_ = add("DT", TypeKind::Dt, 64, false, "iec::DT");
  elementary_["TIME_OF_DAY"] = tod_;
  elementary_["DATE_AND_TIME"] = dt_;
  string_ = string_of(80);
  elementary_["STRING"] = string_;
  elementary_["WSTRING"] = wstring_of(80);
  Type* ui = make(TypeKind::UntypedInt);
  ui->name = "ANY_INT";
  uint_lit_ = ui;
  Type* ur = make(TypeKind::UntypedReal);
  ur->name = "ANY_REAL";
  ureal_lit_ = ur;
  Type* v = make(TypeKind::Void);
  v->name = "VOID";
  v->cpp = "void";
  void_ = v;
  Type* e = make(TypeKind::Error);
  e->name = "<error>";
  e->cpp = "int";
  error_ = e;
}

Type* TypeTable::make(TypeKind k) {
  store_.emplace_back();
  store_.back().kind = k;
  return &store_.back();
}

const Type* TypeTable::elementary(const std::string& n) const {
  auto it = elementary_.find(n);
  return it == elementary_.end() ? nullptr : it->second;
}

const Type* TypeTable::string_of(int64_t length) { return string_type(length, false); }
const Type* TypeTable::wstring_of(int64_t length) { return string_type(length, true); }

const Type* TypeTable::string_type(int64_t length, bool wide) {
  std::map<int64_t, const Type*>& cache = wide ? wstrings_ : strings_;
  auto it = cache.find(length);
  if (it != cache.end()) return it->second;
  const std::string kind = wide ? "WSTRING" : "STRING";
  Type* t = make(TypeKind::String);
  t->length = length;
  t->wide = wide;
  t->name = length == 80 ? kind : kind + "[" + std::to_string(length) + "]";
  t->cpp = std::string(wide ? "iec::WString<" : "iec::String<") + std::to_string(length) + ">";
  t->type_code = wide ? "WSTRING" : "STRING";
  cache[length] = t;
  return t;
}

const Type* TypeTable::array_of(const Type* elem, std::vector<ArrayBounds> dims) {
  Type* t = make(TypeKind::Array);
  t->elem = elem;
  t->dims = std::move(dims);
  std::string n = "ARRAY[";
  std::string cpp = elem->cpp;
  for (std::size_t i = 0; i < t->dims.size(); ++i) {
    if (i) n += ", ";
    n += std::to_string(t->dims[i].lo) + ".." + std::to_string(t->dims[i].hi);
  }
  for (std::size_t i = t->dims.size(); i-- > 0;)
    cpp = "iec::Array<" + cpp + ", " + std::to_string(t->dims[i].lo) + ", " + std::to_string(t->dims[i].hi) + ">";
  t->name = n + "] OF " + elem->name;
  t->cpp = cpp;
  return t;
}

const Type* value_type(const Type* t) {
  while (t && t->kind == TypeKind::Subrange) t = t->base;
  return t;
}

bool same_type(const Type* a, const Type* b) {
  if (a == b) return true;
  if (!a || !b) return false;
  if (a->kind == TypeKind::String && b->kind == TypeKind::String) return a->wide == b->wide;
  if (a->kind == TypeKind::Array && b->kind == TypeKind::Array) {
    if (a->dims.size() != b->dims.size()) return false;
    for (std::size_t i = 0; i < a->dims.size(); ++i)
      if (a->dims[i].lo != b->dims[i].lo || a->dims[i].hi != b->dims[i].hi) return false;
    return same_type(a->elem, b->elem) && a->elem->cpp == b->elem->cpp;
  }
  return false;
}

bool int_fits(__int128 v, const Type* t) {
  if (t->kind == TypeKind::Subrange) return v >= t->lo && v <= t->hi;
  if (t->kind == TypeKind::Enum) return false;
  if (t->kind != TypeKind::Int && t->kind != TypeKind::Bits) return false;
  bool sgn = t->kind == TypeKind::Int && t->is_signed;
  int bits = t->bits;
  if (sgn) {
    __int128 lo = -(static_cast<__int128>(1) << (bits - 1));
    __int128 hi = (static_cast<__int128>(1) << (bits - 1)) - 1;
    return v >= lo && v <= hi;
  }
  return v >= 0 && v <= (static_cast<__int128>(1) << bits) - 1;
}

bool implicitly_converts(const Type* from, const Type* to) {
  if (!from || !to) return false;
  if (from->kind == TypeKind::Error || to->kind == TypeKind::Error) return true;  // already reported
  if (same_type(from, to)) return true;
  const Type* f = value_type(from);
  const Type* t = value_type(to);
  if (f == t) return true;  // subrange <-> its base (constants are range-checked separately)
  if (f->kind == TypeKind::UntypedInt) return t->kind == TypeKind::Int || t->kind == TypeKind::Bits || t->kind == TypeKind::Real;
  if (f->kind == TypeKind::UntypedReal) return t->kind == TypeKind::Real;
  switch (f->kind) {
    case TypeKind::Int:
      if (t->kind == TypeKind::Int) {
        if (f->is_signed == t->is_signed) return t->bits > f->bits;
        return !f->is_signed && t->is_signed && t->bits > f->bits;  // USINT -> INT, UINT -> DINT, …
      }
      if (t->kind == TypeKind::Real) return t->bits == 32 ? f->bits <= 16 : f->bits <= 32;
      return false;
    case TypeKind::Real: return t->kind == TypeKind::Real && t->bits > f->bits;
    case TypeKind::Bits: return t->kind == TypeKind::Bits && t->bits > f->bits;
    case TypeKind::Bool: return false;
    default: return false;
  }
}

const Type* common_type(const Type* a, const Type* b) {
  if (!a || !b) return nullptr;
  if (a->kind == TypeKind::Error) return b;
  if (b->kind == TypeKind::Error) return a;
  const Type* va = value_type(a);
  const Type* vb = value_type(b);
  if (va == vb) return va;
  if (va->kind == TypeKind::String && vb->kind == TypeKind::String && va->wide == vb->wide)
    return va->length >= vb->length ? va : vb;
  if (va->is_untyped() && vb->is_untyped()) {
    return (va->kind == TypeKind::UntypedReal || vb->kind == TypeKind::UntypedReal) ? (va->kind == TypeKind::UntypedReal ? va : vb) : va;
  }
  if (implicitly_converts(va, vb)) return vb;
  if (implicitly_converts(vb, va)) return va;
  return nullptr;
}

std::string int128_to_string(__int128 v) {
  if (v == 0) return "0";
  bool neg = v < 0;
  unsigned __int128 m = neg ? static_cast<unsigned __int128>(-(v + 1)) + 1 : static_cast<unsigned __int128>(v);
  std::string s;
  while (m > 0) {
    s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(m % 10)));
    m /= 10;
  }
  return neg ? "-" + s : s;
}

}  // namespace stc
