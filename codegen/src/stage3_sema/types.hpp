// Stage 3: the semantic type model and the standard's implicit-conversion rules.
#pragma once
#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "stage2_parser/ast.hpp"

namespace stc {

enum class TypeKind {
  Bool, Int, Bits, Real, Time, String,
  Date, Tod, Dt,  // DATE, TIME_OF_DAY, DATE_AND_TIME
  Array, Struct, Enum, Subrange, FunctionBlock, Program,
  UntypedInt, UntypedReal,  // literals before they meet a context
  Void, Error,
};

struct Type;

struct StructMember {
  std::string name;
  const Type* type = nullptr;
  VarDecl* decl = nullptr;
  Initializer* init = nullptr;  // its own initial value or its declared type's
};

struct EnumMember {
  std::string name;
  int64_t value = 0;
  Loc loc;
};

struct ArrayBounds {
  int64_t lo = 0, hi = 0;
};

struct Type {
  TypeKind kind = TypeKind::Error;
  std::string name;     // as shown in diagnostics: 'LREAL', 'ST_Vec3', 'ARRAY[1..3] OF LREAL'
  std::string cpp;      // the C++ spelling
  int bits = 0;         // Int, Bits (BOOL is Bool), Real
  bool is_signed = false;
  int64_t length = 0;   // String capacity
  bool wide = false;    // String: a WSTRING (UTF-16 code units)
  std::vector<ArrayBounds> dims;  // Array (one entry per dimension)
  const Type* elem = nullptr;     // Array element
  std::vector<StructMember> members;  // Struct
  std::vector<EnumMember> values;     // Enum
  const Type* base = nullptr;     // Enum underlying integer, Subrange base, alias target
  int64_t lo = 0, hi = 0;         // Subrange
  Pou* pou = nullptr;             // FunctionBlock, Program
  TypeDecl* decl = nullptr;       // user-declared types
  bool builtin_fb = false;        // standard FB implemented by the support library
  const char* type_code = nullptr;  // iec::TypeCode for elementary types

  bool is_integer() const { return kind == TypeKind::Int || kind == TypeKind::UntypedInt; }
  bool is_real() const { return kind == TypeKind::Real || kind == TypeKind::UntypedReal; }
  bool is_numeric() const { return is_integer() || is_real(); }
  bool is_bits() const { return kind == TypeKind::Bits; }
  bool is_untyped() const { return kind == TypeKind::UntypedInt || kind == TypeKind::UntypedReal; }
  bool is_elementary() const {
    return kind == TypeKind::Bool || kind == TypeKind::Int || kind == TypeKind::Bits || kind == TypeKind::Real ||
           kind == TypeKind::Time || kind == TypeKind::String || is_date();
  }
  bool is_date() const { return kind == TypeKind::Date || kind == TypeKind::Tod || kind == TypeKind::Dt; }
  bool is_pou_instance() const { return kind == TypeKind::FunctionBlock || kind == TypeKind::Program; }
};

// Owns all types of a project; elementary types are created once.
class TypeTable {
 public:
  TypeTable();
  const Type* elementary(const std::string& upper_name) const;  // nullptr if not elementary
  const Type* boolean() const { return bool_; }
  const Type* lreal() const { return lreal_; }
  const Type* dint() const { return dint_; }
  const Type* lint() const { return lint_; }
  const Type* ulint() const { return ulint_; }
  const Type* int16() const { return int_; }
  const Type* time() const { return time_; }
  const Type* date() const { return date_; }
  const Type* tod() const { return tod_; }
  const Type* dt() const { return dt_; }
  const Type* string80() const { return string_; }
  const Type* untyped_int() const { return uint_lit_; }
  const Type* untyped_real() const { return ureal_lit_; }
  const Type* void_type() const { return void_; }
  const Type* error() const { return error_; }

  Type* make(TypeKind k);
  const Type* string_of(int64_t length);
  const Type* wstring_of(int64_t length);
  const Type* string_like(const Type* t, int64_t length) { return t->wide ? wstring_of(length) : string_of(length); }
  const Type* array_of(const Type* elem, std::vector<ArrayBounds> dims);

 private:
  std::deque<Type> store_;
  std::map<std::string, const Type*> elementary_;
  std::map<int64_t, const Type*> strings_, wstrings_;
  const Type* string_type(int64_t length, bool wide);  // STRING[length] or WSTRING[length], made once
  const Type *bool_, *lreal_, *dint_, *lint_, *ulint_, *int_, *time_, *date_, *tod_, *dt_, *string_, *uint_lit_, *ureal_lit_, *void_,
      *error_;
};

// The underlying type used for arithmetic: subranges act as their base type.
const Type* value_type(const Type* t);

bool same_type(const Type* a, const Type* b);
// IEC 61131-3 implicit conversions (widening that cannot lose a value).
bool implicitly_converts(const Type* from, const Type* to);
// The type both operands convert to, or nullptr.
const Type* common_type(const Type* a, const Type* b);
// Does an integer constant fit the (integer, bit-string or subrange) type?
bool int_fits(__int128 v, const Type* t);

std::string int128_to_string(__int128 v);

}  // namespace stc
