#include "cse.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <set>
#include <sstream>

namespace gaitgen {
using GiNaC::ex;

std::string OpCount::str() const {
  std::ostringstream os;
  os << add << " add, " << mul << " mul, " << div << " div, " << calls << " calls (" << total() << " total)";
  return os.str();
}

namespace {

std::string number(const GiNaC::numeric& v) {
  if (v.is_integer() && GiNaC::abs(v) < 1000000) return std::to_string(v.to_long()) + ".0";  // exact and short
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v.to_double());
  std::string s(buf);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// GiNaC's internal forms are not a function of the mathematics alone: it orders the operands of
// sums and products by hash values seeded with the addresses of type names (which move from run
// to run with ASLR), and mul::eval normalizes the sign of each sum factor by its "first" term in
// that order, so one run holds m*(a - b) where the next holds -m*(b - a). Printing GiNaC's trees
// directly made every run emit different text. The printer therefore works on its own DAG:
// every sum is stored with the sign that makes its first term (in a structural order) positive,
// signs travel on the edges, and operands of sums and products are sorted by a structural hash
// (names, numbers and shape only), ties broken by a full structural comparison.
struct Ref {
  int node = -1;
  bool neg = false;
};

struct Node {
  enum Kind { number, symbol, constant, add, mul, power, function } kind = number;
  std::string text;           // number: its C++ literal; symbol/constant/function: the name
  GiNaC::numeric value = 1;   // number: |value|; mul: |coefficient|; power: the numeric exponent
  bool numeric_exponent = false;
  std::vector<Ref> children;  // add: terms; mul: factors; power: base (and a symbolic exponent)
  std::uint64_t hash = 0;     // structural, independent of the process
};

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0x100000001b3ULL;
}

std::uint64_t text_hash(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

class Printer {
 public:
  explicit Printer(const std::vector<Assignment>& outputs) {
    std::vector<Ref> roots;
    for (const auto& a : outputs) roots.push_back(canon(a.value));
    for (const Ref& r : roots) count(r.node);
    int next = 0;
    for (int id : order_) {
      if (uses_[id] < 2) continue;
      const Node& n = nodes_[id];
      std::string name;
      if (n.kind == Node::function && n.children.size() == 1 && !n.children[0].neg &&
          nodes_[n.children[0].node].kind == Node::symbol && (n.text == "sin" || n.text == "cos"))
        name = std::string(1, n.text[0]) + "_" + nodes_[n.children[0].node].text;
      if (name.empty()) name = "t" + std::to_string(next++);
      temp_names_[id] = name;
    }
    // Which nodes need a sine or cosine (post-order: children first), and the batched ones.
    std::map<int, bool> needs_trig;
    for (int id : order_) {
      const Node& n = nodes_[id];
      bool needs = false;
      for (const Ref& c : n.children) needs = needs || needs_trig[c.node];
      if (!needs && n.kind == Node::function && n.children.size() == 1 && (n.text == "sin" || n.text == "cos")) {
        const Ref& arg = n.children[0];
        int slot = -1;
        for (std::size_t i = 0; i < trig_args_.size(); ++i)
          if (trig_args_[i].node == arg.node && trig_args_[i].neg == arg.neg) slot = static_cast<int>(i);
        if (slot < 0) {
          slot = static_cast<int>(trig_args_.size());
          trig_args_.push_back(arg);
        }
        trig_slot_[id] = slot;
        needs = true;
      }
      needs_trig[id] = needs;
    }
    // Temporaries the arguments may need, then the batch, then the rest (each part in post-order).
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        block_.trig_position = block_.temporaries.size();
        for (const Ref& a : trig_args_) block_.trig_arguments.push_back(print(a, 0));
        block_.ops.calls += static_cast<int>(trig_args_.size());
      }
      for (int id : order_) {
        if (needs_trig[id] != (pass == 1)) continue;
        auto it = temp_names_.find(id);
        if (it != temp_names_.end()) block_.temporaries.emplace_back(it->second, print_node(id, 0));
      }
    }
    for (std::size_t i = 0; i < outputs.size(); ++i) block_.outputs.emplace_back(outputs[i].target, print(roots[i], 0));
    block_.symbols_used.assign(symbols_.begin(), symbols_.end());
  }
  CodeBlock take() { return std::move(block_); }

 private:
  // ---- canonical DAG ----
  int intern(Node n) {
    std::ostringstream key;
    key << n.kind << '|' << n.text << '|' << number(n.value) << '|' << n.numeric_exponent;
    for (const Ref& c : n.children) key << (c.neg ? " -" : " +") << c.node;
    const auto found = ids_.find(key.str());
    if (found != ids_.end()) return found->second;
    std::uint64_t h = mix(text_hash(n.text), static_cast<std::uint64_t>(n.kind) + 1);
    {
      std::ostringstream v;
      v << number(n.value) << n.numeric_exponent;
      h = mix(h, text_hash(v.str()));
    }
    for (const Ref& c : n.children) h = mix(h, mix(nodes_[c.node].hash, c.neg ? 2 : 1));
    n.hash = h;
    nodes_.push_back(std::move(n));
    const int id = static_cast<int>(nodes_.size()) - 1;
    ids_.emplace(key.str(), id);
    return id;
  }

  int compare(int a, int b) const {
    if (a == b) return 0;
    const Node &x = nodes_[a], &y = nodes_[b];
    if (x.hash != y.hash) return x.hash < y.hash ? -1 : 1;
    if (x.kind != y.kind) return x.kind < y.kind ? -1 : 1;
    if (x.text != y.text) return x.text < y.text ? -1 : 1;
    if (x.value != y.value && number(x.value) != number(y.value)) return x.value < y.value ? -1 : 1;
    if (x.children.size() != y.children.size()) return x.children.size() < y.children.size() ? -1 : 1;
    for (std::size_t i = 0; i < x.children.size(); ++i) {
      if (const int c = compare(x.children[i].node, y.children[i].node)) return c;
      if (x.children[i].neg != y.children[i].neg) return x.children[i].neg ? 1 : -1;
    }
    return 0;
  }

  void sort_refs(std::vector<Ref>& refs) const {
    std::sort(refs.begin(), refs.end(), [this](const Ref& a, const Ref& b) {
      const int c = compare(a.node, b.node);
      return c != 0 ? c < 0 : (!a.neg && b.neg);
    });
  }

  Ref canon(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    const Ref r = build(e);
    memo_.emplace(e, r);
    return r;
  }

  // The canonical node of `e` (see Ref): numbers and constants by their magnitude, the sign on
  // the edge.
  Ref build(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(e);
      return number_ref(GiNaC::abs(v), v.is_negative());
    }
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      Node n;
      n.kind = Node::symbol;
      n.text = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
      symbols_.insert(n.text);
      return {intern(n), false};
    }
    if (GiNaC::is_a<GiNaC::constant>(e)) {
      const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e));
      return number_ref(GiNaC::abs(v), v.is_negative());
    }
    if (GiNaC::is_a<GiNaC::add>(e)) return build_sum(e);
    if (GiNaC::is_a<GiNaC::mul>(e)) return build_product(e);
    if (GiNaC::is_a<GiNaC::power>(e)) return build_power(e);
    if (GiNaC::is_a<GiNaC::function>(e)) {
      Node n;
      n.kind = Node::function;
      n.text = GiNaC::ex_to<GiNaC::function>(e).get_name();
      for (std::size_t i = 0; i < e.nops(); ++i) n.children.push_back(canon(e.op(i)));
      return {intern(n), false};
    }
    throw std::runtime_error("code generation: unsupported expression node");
  }

  Ref number_ref(const GiNaC::numeric& magnitude, bool neg) {
    Node n;
    n.kind = Node::number;
    n.value = magnitude;
    n.text = number(magnitude);
    return {intern(n), neg};
  }

  // A sum, its terms sorted and its sign chosen so that the first term is positive.
  Ref build_sum(const ex& e) {
    Node n;
    n.kind = Node::add;
    for (std::size_t i = 0; i < e.nops(); ++i) n.children.push_back(canon(e.op(i)));
    sort_refs(n.children);
    const bool neg = n.children.front().neg;
    if (neg)
      for (Ref& c : n.children) c.neg = !c.neg;
    return {intern(n), neg};
  }

  // A product: the numeric factors folded into one positive coefficient, the factors' signs
  // onto the edge, the factors sorted; a lone factor or a lone coefficient is that node itself.
  Ref build_product(const ex& e) {
    Node n;
    n.kind = Node::mul;
    bool neg = false;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      const ex f = e.op(i);
      if (GiNaC::is_a<GiNaC::numeric>(f)) {
        const GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(f);
        neg = neg != c.is_negative();
        n.value *= GiNaC::abs(c);
        continue;
      }
      Ref r = canon(f);
      neg = neg != r.neg;
      r.neg = false;
      n.children.push_back(r);
    }
    sort_refs(n.children);
    if (n.value == 1 && n.children.size() == 1) return {n.children[0].node, neg};
    if (n.children.empty()) return number_ref(n.value, neg);
    return {intern(n), neg};
  }

  // base^exponent; a numeric exponent is kept on the node, and (-b)^k = (-1)^k b^k for integer k.
  Ref build_power(const ex& e) {
    Node n;
    n.kind = Node::power;
    Ref base = canon(e.op(0));
    const ex expo = e.op(1);
    bool neg = false;
    if (GiNaC::is_a<GiNaC::numeric>(expo)) {
      n.numeric_exponent = true;
      n.value = GiNaC::ex_to<GiNaC::numeric>(expo);
      if (n.value.is_integer() && base.neg) {
        neg = n.value.is_odd();
        base.neg = false;
      }
      n.children.push_back(base);
    } else {
      n.children.push_back(base);
      n.children.push_back(canon(expo));
    }
    return {intern(n), neg};
  }

  bool is_leaf(int id) const { return nodes_[id].kind == Node::number || nodes_[id].kind == Node::symbol; }

  void count(int id) {
    if (is_leaf(id)) return;
    if (uses_[id]++ > 0) return;
    const Node& n = nodes_[id];
    for (const Ref& c : n.children) count(c.node);
    // b^k with small integer k is printed as b*b*..., so a compound base is used k times.
    if (n.kind == Node::power && n.numeric_exponent) {
      const GiNaC::numeric k = GiNaC::abs(n.value);
      if (k.is_integer() && k >= 2 && k <= 4)
        for (int extra = 1; extra < k.to_int(); ++extra) count(n.children[0].node);
    }
    order_.push_back(id);  // post-order: children before parents
  }

  // ---- printing ----
  // prec: 0 = any, 1 = inside a sum, 2 = inside a product, 3 = needs an atom
  std::string print(const Ref& r, int prec) {
    if (!r.neg) return print_id(r.node, prec);
    return wrap("-" + print_id(r.node, 2), prec >= 1);
  }

  std::string print_id(int id, int prec) {
    auto it = temp_names_.find(id);
    if (it != temp_names_.end()) return it->second;
    return print_node(id, prec);
  }

  std::string print_node(int id, int prec) {
    const Node& n = nodes_[id];
    switch (n.kind) {
      case Node::number:
      case Node::symbol:
      case Node::constant:
        return n.text;
      case Node::add:
        return wrap(print_add(n), prec > 1);
      case Node::mul:
        return print_mul(n, prec);
      case Node::power:
        return print_power(n.children[0], n, prec);
      case Node::function: {
        const auto batched = trig_slot_.find(id);
        if (batched != trig_slot_.end())  // counted once per argument, with the batch
          return std::string(n.text == "sin" ? "sin_of[" : "cos_of[") + std::to_string(batched->second) + "]";
        std::string s = "std::" + n.text + "(";
        for (std::size_t i = 0; i < n.children.size(); ++i) s += (i ? ", " : "") + print(n.children[i], 0);
        ++block_.ops.calls;
        return s + ")";
      }
    }
    throw std::runtime_error("code generation: unsupported expression node");
  }

  static std::string wrap(const std::string& s, bool parens) { return parens ? "(" + s + ")" : s; }

  std::string print_add(const Node& n) {
    std::string s;
    for (std::size_t i = 0; i < n.children.size(); ++i) {
      const Ref& t = n.children[i];
      const std::string body = print_id(t.node, t.neg ? 2 : 1);
      if (i == 0) s = t.neg ? "-" + body : body;
      else s += (t.neg ? " - " : " + ") + body;
      if (i > 0) ++block_.ops.add;
    }
    return s;
  }

  std::string print_mul(const Node& n, int prec) {
    std::vector<std::string> num, den;
    if (n.value != 1) num.push_back(number(n.value));
    for (const Ref& f : n.children) {
      const Node& fn = nodes_[f.node];
      if (!temp_names_.count(f.node) && fn.kind == Node::power && fn.numeric_exponent && fn.value.is_negative()) {
        Node flipped = fn;
        flipped.value = -fn.value;
        den.push_back(print_power(fn.children[0], flipped, 2));
        continue;
      }
      num.push_back(print(f, 2));
    }
    std::string s;
    for (std::size_t i = 0; i < num.size(); ++i) s += (i ? "*" : "") + num[i];
    if (num.size() > 1) block_.ops.mul += static_cast<int>(num.size()) - 1;
    if (s.empty()) s = "1.0";
    if (!den.empty()) {
      std::string d;
      for (std::size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
      block_.ops.mul += static_cast<int>(den.size()) - 1;
      ++block_.ops.div;
      s += "/" + wrap(d, den.size() > 1);
    }
    return wrap(s, prec > 2 && (num.size() + den.size() > 1));
  }

  // base^exponent, the exponent taken from `p` (a power node, possibly with a flipped exponent).
  std::string print_power(const Ref& base, const Node& p, int prec) {
    if (p.numeric_exponent) {
      const GiNaC::numeric& n = p.value;
      const std::string b = print(base, 3);
      if (n.is_integer() && n.is_positive() && n <= 4) {
        const int k = n.to_int();
        std::string s = b;
        for (int i = 1; i < k; ++i) s += "*" + b;
        block_.ops.mul += k - 1;
        return wrap(s, prec >= 2);
      }
      if (n == 1) return b;
      if (n == -1) {
        ++block_.ops.div;
        return wrap("1.0/" + b, prec >= 2);
      }
      if (n == GiNaC::numeric(1, 2)) {
        ++block_.ops.calls;
        return "std::sqrt(" + print(base, 0) + ")";
      }
      if (n == GiNaC::numeric(-1, 2)) {
        ++block_.ops.calls;
        ++block_.ops.div;
        return wrap("1.0/std::sqrt(" + print(base, 0) + ")", prec >= 2);
      }
      if (n.is_integer() && n.is_negative() && n >= -4) {
        const int k = -n.to_int();
        std::string s = b;
        for (int i = 1; i < k; ++i) s += "*" + b;
        block_.ops.mul += k - 1;
        ++block_.ops.div;
        return wrap("1.0/(" + s + ")", prec >= 2);
      }
      ++block_.ops.calls;
      return "std::pow(" + print(base, 0) + ", " + number(n) + ")";
    }
    ++block_.ops.calls;
    return "std::pow(" + print(base, 0) + ", " + print(p.children[1], 0) + ")";
  }

  std::vector<Node> nodes_;
  std::map<std::string, int> ids_;
  std::map<ex, Ref, GiNaC::ex_is_less> memo_;
  std::map<int, int> uses_;
  std::map<int, std::string> temp_names_;
  std::vector<int> order_;
  std::vector<Ref> trig_args_;      // distinct arguments of the batched sines and cosines
  std::map<int, int> trig_slot_;    // batched sin/cos node -> index into trig_args_
  std::set<std::string> symbols_;
  CodeBlock block_;
};

}  // namespace

CodeBlock eliminate_common_subexpressions(const std::vector<Assignment>& outputs) {
  return Printer(outputs).take();
}

}  // namespace gaitgen
