// graspscope: engine/gsnet/python_pickle.cpp — the pickle of a torch.save checkpoint.
//
// LibTorch's own torch::pickle_load stops at opcodes that Python's pickler emits for ordinary
// checkpoints (APPEND for a one-element list, e.g. an optimizer's param_groups), so the pickle is
// read here: a small stack machine over the opcodes of protocols 0–5 that torch.save produces.
#include "engine/gsnet/python_pickle.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <unordered_map>
#include <unordered_set>

namespace graspscope::gsnet {
namespace {

PyRef make(PyValue::Kind kind) {
  auto v = std::make_shared<PyValue>();
  v->kind = kind;
  return v;
}

PyRef makeInt(std::int64_t i) {
  PyRef v = make(PyValue::Kind::Int);
  v->integer = i;
  return v;
}

PyRef makeString(std::string s) {
  PyRef v = make(PyValue::Kind::String);
  v->text = std::move(s);
  return v;
}

// The element type of a storage class named in a persistent id ("torch.FloatStorage").
bool storageTypeNamed(const std::string& name, StorageType& type) {
  using T = StorageType;
  static const std::map<std::string, StorageType> kTypes = {
      {"torch.FloatStorage", T::Float},  {"torch.DoubleStorage", T::Double},
      {"torch.HalfStorage", T::Half},    {"torch.BFloat16Storage", T::BFloat16},
      {"torch.LongStorage", T::Long},    {"torch.IntStorage", T::Int},
      {"torch.ShortStorage", T::Short},  {"torch.CharStorage", T::Char},
      {"torch.ByteStorage", T::Byte},    {"torch.BoolStorage", T::Bool},
      {"torch.UntypedStorage", T::Byte}, {"torch.storage.UntypedStorage", T::Byte}};
  const auto it = kTypes.find(name);
  if (it == kTypes.end()) return false;
  type = it->second;
  return true;
}

class Unpickler {
 public:
  Unpickler(const std::vector<char>& data, const std::string& source)
      : data_(data), source_(source) {}

  PyRef run() {
    while (true) {
      const std::size_t at = pos_;
      const auto op = static_cast<unsigned char>(byte());
      if (op == '.') {  // STOP
        if (stack_.size() != 1) fail(at, "STOP with " + std::to_string(stack_.size()) + " values");
        return stack_.back();
      }
      step(op, at);
    }
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw TorchSaveError(source_ + ": bad pickle at byte " + std::to_string(at) + ": " + what);
  }

  char byte() {
    if (pos_ >= data_.size())
      throw TorchSaveError(source_ + ": the pickle ends early (truncated at byte " +
                           std::to_string(pos_) + ")");
    return data_[pos_++];
  }
  std::string bytes(std::uint64_t n) {
    if (n > data_.size() - pos_)
      throw TorchSaveError(source_ + ": the pickle ends early (truncated at byte " +
                           std::to_string(data_.size()) + ")");
    std::string s(data_.data() + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::uint64_t unsignedLE(int n) {
    const std::string b = bytes(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i)
      v = (v << 8) | static_cast<unsigned char>(b[static_cast<std::size_t>(i)]);
    return v;
  }
  // Two's complement little-endian integer of n bytes (LONG1 / LONG4).
  std::int64_t signedLE(std::uint64_t n, std::size_t at) {
    if (n == 0) return 0;
    if (n > 8) fail(at, "integer wider than 64 bits");
    std::uint64_t v = unsignedLE(static_cast<int>(n));
    if (n < 8 && (v >> (8 * n - 1)) != 0) v |= ~std::uint64_t{0} << (8 * n);
    return static_cast<std::int64_t>(v);
  }
  std::string line() {
    std::string s;
    for (char c = byte(); c != '\n'; c = byte())
      s.push_back(c);
    return s;
  }

  PyRef pop(std::size_t at) {
    if (stack_.empty() || (!marks_.empty() && stack_.size() <= marks_.back()))
      fail(at, "stack underflow");
    PyRef v = stack_.back();
    stack_.pop_back();
    return v;
  }
  PyRef& top(std::size_t at) {
    if (stack_.empty()) fail(at, "stack underflow");
    return stack_.back();
  }
  // Values above the last MARK, which is removed.
  std::vector<PyRef> popMark(std::size_t at) {
    if (marks_.empty()) fail(at, "no MARK");
    const std::size_t m = marks_.back();
    marks_.pop_back();
    std::vector<PyRef> items(stack_.begin() + static_cast<std::ptrdiff_t>(m), stack_.end());
    stack_.resize(m);
    return items;
  }
  PyRef tuple(std::vector<PyRef> items) {
    PyRef t = make(PyValue::Kind::Tuple);
    t->items = std::move(items);
    return t;
  }
  // True when `target` is `from` or inside it. Values are shared_ptr nodes: a container put
  // into itself (possible through the memo: BINGET of a list, then APPEND) would be a reference
  // cycle that is never freed. torch.save never writes one, so it is refused as damage.
  static bool reaches(const PyRef& from, const PyValue* target) {
    std::vector<const PyValue*> todo{from.get()};
    std::unordered_set<const PyValue*> seen;
    while (!todo.empty()) {
      const PyValue* v = todo.back();
      todo.pop_back();
      if (v == target) return true;
      if (!seen.insert(v).second) continue;
      for (const PyRef& item : v->items)
        todo.push_back(item.get());
      for (const auto& [key, value] : v->entries) {
        todo.push_back(key.get());
        todo.push_back(value.get());
      }
    }
    return false;
  }
  void refuseCycle(const PyRef& container, const std::vector<PyRef>& items, std::size_t at) const {
    for (const PyRef& item : items)
      if (reaches(item, container.get()))
        fail(at, "a " + container->typeName() + " that holds itself (not a torch.save checkpoint)");
  }

  void append(PyRef& list, std::vector<PyRef> items, std::size_t at) {
    refuseCycle(list, items, at);
    if (list->kind == PyValue::Kind::List) {
      list->items.insert(list->items.end(), items.begin(), items.end());
    } else if (list->kind != PyValue::Kind::Object) {  // objects' extend() is not modelled
      fail(at, "APPEND to a " + list->typeName());
    }
  }
  void setItems(PyRef& dict, std::vector<PyRef> kv, std::size_t at) {
    if (kv.size() % 2 != 0) fail(at, "odd number of SETITEMS values");
    if (dict->kind == PyValue::Kind::Object) return;  // a __setitem__ we do not model
    if (dict->kind != PyValue::Kind::Dict) fail(at, "SETITEM on a " + dict->typeName());
    refuseCycle(dict, kv, at);
    for (std::size_t i = 0; i < kv.size(); i += 2)
      dict->entries.emplace_back(kv[i], kv[i + 1]);
  }
  void memoPut(std::uint64_t index, std::size_t at) { memo_[index] = top(at); }
  PyRef memoGet(std::uint64_t index, std::size_t at) {
    const auto it = memo_.find(index);
    if (it == memo_.end()) fail(at, "memo " + std::to_string(index) + " is unset");
    return it->second;
  }

  static std::int64_t asInt(const PyRef& v, std::size_t at, const Unpickler& self) {
    if (v->kind == PyValue::Kind::Int) return v->integer;
    if (v->kind == PyValue::Kind::Bool) return v->boolean ? 1 : 0;
    self.fail(at, "expected an int, got a " + v->typeName());
  }
  std::vector<std::int64_t> intTuple(const PyRef& v, std::size_t at) const {
    if (v->kind != PyValue::Kind::Tuple && v->kind != PyValue::Kind::List)
      fail(at, "expected a tuple of ints, got a " + v->typeName());
    std::vector<std::int64_t> out;
    for (const PyRef& i : v->items)
      out.push_back(asInt(i, at, *this));
    return out;
  }

  // torch._utils._rebuild_tensor_v2(storage, offset, size, stride, requires_grad, hooks, ...).
  PyRef rebuildTensor(const PyRef& args, std::size_t at) {
    if (args->kind != PyValue::Kind::Tuple || args->items.size() < 4)
      fail(at, "tensor rebuild needs (storage, offset, size, stride)");
    const PyRef& storage = args->items[0];
    if (storage->kind != PyValue::Kind::Storage) fail(at, "tensor rebuild without a storage");
    const std::int64_t offset = asInt(args->items[1], at, *this);
    TensorRecord r;
    r.size = intTuple(args->items[2], at);
    r.stride = intTuple(args->items[3], at);
    if (r.size.size() != r.stride.size()) fail(at, "tensor size and stride differ in length");
    // The furthest element the view reads; damaged sizes may overflow 64 bits, which is refused.
    std::int64_t last = offset;
    bool overflow = false;
    for (std::size_t d = 0; d < r.size.size(); ++d) {
      if (r.size[d] < 0 || r.stride[d] < 0) fail(at, "negative tensor size or stride");
      std::int64_t reach = 0;
      if (r.size[d] == 0)
        r.empty = true;
      else
        overflow = overflow || __builtin_mul_overflow(r.size[d] - 1, r.stride[d], &reach) ||
                   __builtin_add_overflow(last, reach, &last);
    }
    if (offset < 0 || (!r.empty && (overflow || last >= storage->integer)))
      fail(at, "tensor view outside its storage '" + storage->text + "'");
    r.storage = storage->text;
    r.type = storage->storageType;
    r.storageNumel = storage->integer;
    r.offset = offset;
    PyRef t = make(PyValue::Kind::Tensor);
    t->tensorRecord = std::move(r);
    return t;
  }

  PyRef reduce(const PyRef& callable, const PyRef& args, std::size_t at) {
    const std::string name = callable->kind == PyValue::Kind::Global ? callable->text : "";
    if (name == "collections.OrderedDict" || name == "builtins.dict") {
      PyRef d = make(PyValue::Kind::Dict);
      // OrderedDict([(k, v), ...]) when pickled with its items as an argument.
      if (args->kind == PyValue::Kind::Tuple && !args->items.empty())
        for (const PyRef& kv : args->items[0]->items)
          if (kv->items.size() == 2) d->entries.emplace_back(kv->items[0], kv->items[1]);
      return d;
    }
    if (name == "torch._utils._rebuild_tensor_v2" || name == "torch._utils._rebuild_tensor")
      return rebuildTensor(args, at);
    // LibTorch's own pickler (torch::pickle_save) tags containers with their static types and
    // writes typed lists through builders; Python's torch.load unwraps both.
    if (name == "torch.jit._pickle.restore_type_tag") {
      if (args->kind != PyValue::Kind::Tuple || args->items.empty())
        fail(at, "restore_type_tag without a value");
      return args->items[0];
    }
    if (name.rfind("torch.jit._pickle.build_", 0) == 0 && args->kind == PyValue::Kind::Tuple &&
        args->items.size() == 1 && args->items[0]->kind == PyValue::Kind::List)
      return args->items[0];
    if (name == "torch._utils._rebuild_parameter" ||
        name == "torch._utils._rebuild_parameter_with_state") {
      if (args->kind != PyValue::Kind::Tuple || args->items.empty() ||
          args->items[0]->kind != PyValue::Kind::Tensor)
        fail(at, "parameter rebuild without a tensor");
      return args->items[0];
    }
    PyRef o = make(PyValue::Kind::Object);
    o->text = name.empty() ? callable->typeName() : name;
    o->items = args->items;
    return o;
  }

  PyRef persistentLoad(const PyRef& pid, std::size_t at) {
    // torch.save: ('storage', storage class, key, location, numel).
    if (pid->kind != PyValue::Kind::Tuple || pid->items.size() < 5 ||
        pid->items[0]->kind != PyValue::Kind::String || pid->items[0]->text != "storage")
      fail(at, "unknown persistent id (not a torch storage)");
    const PyRef& cls = pid->items[1];
    StorageType type = StorageType::Float;
    if (cls->kind != PyValue::Kind::Global || !storageTypeNamed(cls->text, type))
      fail(at, "unsupported storage type " +
                   (cls->kind == PyValue::Kind::Global ? cls->text : cls->typeName()));
    if (pid->items[2]->kind != PyValue::Kind::String) fail(at, "storage key is no string");
    PyRef s = make(PyValue::Kind::Storage);
    s->text = pid->items[2]->text;
    s->integer = asInt(pid->items[4], at, *this);
    if (s->integer < 0) fail(at, "negative storage size");
    s->storageType = type;
    s->items = pid->items;
    return s;
  }

  void step(unsigned char op, std::size_t at) {
    using K = PyValue::Kind;
    switch (op) {
      case 0x80:  // PROTO
        if (static_cast<unsigned char>(byte()) > 5) fail(at, "pickle protocol above 5");
        break;
      case 0x95:  // FRAME
        unsignedLE(8);
        break;
      case '(':  // MARK
        marks_.push_back(stack_.size());
        break;
      case '}':  // EMPTY_DICT
        stack_.push_back(make(K::Dict));
        break;
      case ']':   // EMPTY_LIST
      case 0x8f:  // EMPTY_SET
        stack_.push_back(make(K::List));
        break;
      case ')':  // EMPTY_TUPLE
        stack_.push_back(make(K::Tuple));
        break;
      case 't':  // TUPLE
        stack_.push_back(tuple(popMark(at)));
        break;
      case 0x85:    // TUPLE1
      case 0x86:    // TUPLE2
      case 0x87: {  // TUPLE3
        const std::size_t n = op - 0x84u;
        std::vector<PyRef> items(n);
        for (std::size_t i = n; i-- > 0;)
          items[i] = pop(at);
        stack_.push_back(tuple(std::move(items)));
        break;
      }
      case 'l': {  // LIST
        PyRef l = make(K::List);
        l->items = popMark(at);
        stack_.push_back(l);
        break;
      }
      case 0x91: {  // FROZENSET
        PyRef l = make(K::List);
        l->items = popMark(at);
        stack_.push_back(l);
        break;
      }
      case 'd': {  // DICT
        PyRef d = make(K::Dict);
        setItems(d, popMark(at), at);
        stack_.push_back(d);
        break;
      }
      case 'a': {  // APPEND
        PyRef v = pop(at);
        append(top(at), {v}, at);
        break;
      }
      case 'e':     // APPENDS
      case 0x90: {  // ADDITEMS
        std::vector<PyRef> items = popMark(at);
        append(top(at), std::move(items), at);
        break;
      }
      case 's': {  // SETITEM
        PyRef v = pop(at);
        PyRef k = pop(at);
        setItems(top(at), {k, v}, at);
        break;
      }
      case 'u': {  // SETITEMS
        std::vector<PyRef> kv = popMark(at);
        setItems(top(at), std::move(kv), at);
        break;
      }
      case 'J':  // BININT
        stack_.push_back(makeInt(static_cast<std::int32_t>(unsignedLE(4))));
        break;
      case 'K':  // BININT1
        stack_.push_back(makeInt(static_cast<std::int64_t>(unsignedLE(1))));
        break;
      case 'M':  // BININT2
        stack_.push_back(makeInt(static_cast<std::int64_t>(unsignedLE(2))));
        break;
      case 0x8a:  // LONG1
        stack_.push_back(makeInt(signedLE(unsignedLE(1), at)));
        break;
      case 0x8b:  // LONG4
        stack_.push_back(makeInt(signedLE(unsignedLE(4), at)));
        break;
      case 'G': {  // BINFLOAT, big-endian
        const std::string b = bytes(8);
        std::uint64_t bits = 0;
        for (char c : b)
          bits = (bits << 8) | static_cast<unsigned char>(c);
        PyRef f = make(K::Float);
        std::memcpy(&f->real, &bits, sizeof bits);
        stack_.push_back(f);
        break;
      }
      case 'N':  // NONE
        stack_.push_back(make(K::None));
        break;
      case 0x88:    // NEWTRUE
      case 0x89: {  // NEWFALSE
        PyRef b = make(K::Bool);
        b->boolean = op == 0x88;
        stack_.push_back(b);
        break;
      }
      case 'X':  // BINUNICODE
      case 'B':  // BINBYTES
      case 'T':  // BINSTRING
        stack_.push_back(makeString(bytes(unsignedLE(4))));
        break;
      case 0x8c:  // SHORT_BINUNICODE
      case 'C':   // SHORT_BINBYTES
      case 'U':   // SHORT_BINSTRING
        stack_.push_back(makeString(bytes(unsignedLE(1))));
        break;
      case 0x8d:  // BINUNICODE8
      case 0x8e:  // BINBYTES8
        stack_.push_back(makeString(bytes(unsignedLE(8))));
        break;
      case 'q':  // BINPUT
        memoPut(unsignedLE(1), at);
        break;
      case 'r':  // LONG_BINPUT
        memoPut(unsignedLE(4), at);
        break;
      case 0x94:  // MEMOIZE
        memoPut(memo_.size(), at);
        break;
      case 'h':  // BINGET
        stack_.push_back(memoGet(unsignedLE(1), at));
        break;
      case 'j':  // LONG_BINGET
        stack_.push_back(memoGet(unsignedLE(4), at));
        break;
      case 'c': {  // GLOBAL
        PyRef g = make(K::Global);
        const std::string module = line();
        g->text = module + "." + line();
        stack_.push_back(g);
        break;
      }
      case 0x93: {  // STACK_GLOBAL
        PyRef name = pop(at);
        PyRef module = pop(at);
        if (name->kind != K::String || module->kind != K::String)
          fail(at, "STACK_GLOBAL needs two strings");
        PyRef g = make(K::Global);
        g->text = module->text + "." + name->text;
        stack_.push_back(g);
        break;
      }
      case 'R': {  // REDUCE
        PyRef args = pop(at);
        PyRef callable = pop(at);
        stack_.push_back(reduce(callable, args, at));
        break;
      }
      case 0x81: {  // NEWOBJ
        PyRef args = pop(at);
        PyRef cls = pop(at);
        stack_.push_back(reduce(cls, args, at));
        break;
      }
      case 'b': {  // BUILD: obj.__setstate__(state)
        PyRef state = pop(at);
        PyRef& object = top(at);
        // A TorchScript module (graspscope's own weight files) keeps its attributes in a dict
        // state: kept as the object's entries. Other states (an OrderedDict's _metadata) are
        // not needed.
        if (object->kind == K::Object && state->kind == K::Dict) {
          refuseCycle(object, {state}, at);
          object->entries.insert(object->entries.end(), state->entries.begin(),
                                 state->entries.end());
        }
        break;
      }
      case 'Q': {  // BINPERSID
        PyRef pid = pop(at);
        stack_.push_back(persistentLoad(pid, at));
        break;
      }
      case '0':  // POP
        if (!marks_.empty() && marks_.back() == stack_.size()) {
          marks_.pop_back();
        } else {
          pop(at);
        }
        break;
      case '1':  // POP_MARK
        popMark(at);
        break;
      case '2':  // DUP
        stack_.push_back(top(at));
        break;
      default: {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", op);
        fail(at, std::string("unsupported pickle opcode ") + hex);
      }
    }
  }

  const std::vector<char>& data_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::vector<PyRef> stack_;
  std::vector<std::size_t> marks_;
  std::unordered_map<std::uint64_t, PyRef> memo_;
};

}  // namespace

std::size_t elementSize(StorageType type) {
  switch (type) {
    case StorageType::Double:
    case StorageType::Long:
      return 8;
    case StorageType::Float:
    case StorageType::Int:
      return 4;
    case StorageType::Half:
    case StorageType::BFloat16:
    case StorageType::Short:
      return 2;
    case StorageType::Char:
    case StorageType::Byte:
    case StorageType::Bool:
      return 1;
  }
  return 1;
}

std::shared_ptr<const PyValue> PyValue::find(const std::string& key) const {
  for (const auto& [k, v] : entries)
    if (k->kind == Kind::String && k->text == key) return v;
  return nullptr;
}

std::string PyValue::typeName() const {
  switch (kind) {
    case Kind::None:
      return "None";
    case Kind::Bool:
      return "bool";
    case Kind::Int:
      return "int";
    case Kind::Float:
      return "float";
    case Kind::String:
      return "str";
    case Kind::Tuple:
      return "tuple";
    case Kind::List:
      return "list";
    case Kind::Dict:
      return "dict";
    case Kind::Global:
      return "global " + text;
    case Kind::Storage:
      return "storage";
    case Kind::Tensor:
      return "tensor";
    case Kind::Object:
      return "object " + text;
  }
  return "value";
}

PyRef unpickle(const std::vector<char>& data, const std::string& source) {
  return Unpickler(data, source).run();
}

}  // namespace graspscope::gsnet
