// graspscope: io/formats/annotation_xml.cpp
#include "io/formats/annotation_xml.h"

#include <cstdio>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

namespace graspscope::io {
namespace {

// A minimal reader for the element-only XML GraspNet writes: nested tags with text, no
// attributes that matter. Enough for this schema, and every malformation is an error.
struct Element {
  std::string tag, text;
  std::vector<Element> children;
};

class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& source) : s_(text), src_(source) {}
  Element document() {
    skipMisc();
    Element root = element();
    skipMisc();
    if (pos_ < s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(src_, "malformed annotation XML at byte " + std::to_string(pos_) + ": " + why);
  }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_])))
      ++pos_;
  }
  void skipMisc() {  // declarations, comments, whitespace
    for (;;) {
      skipSpace();
      if (s_.compare(pos_, 2, "<?") == 0) {
        const auto e = s_.find("?>", pos_);
        if (e == std::string::npos) fail("unterminated declaration");
        pos_ = e + 2;
      } else if (s_.compare(pos_, 4, "<!--") == 0) {
        const auto e = s_.find("-->", pos_);
        if (e == std::string::npos) fail("unterminated comment");
        pos_ = e + 3;
      } else {
        return;
      }
    }
  }
  Element element() {
    if (pos_ >= s_.size() || s_[pos_] != '<') fail("expected an element");
    const auto close = s_.find('>', pos_);
    if (close == std::string::npos) fail("unterminated tag");
    std::string head = s_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    Element e;
    const bool selfClosing = !head.empty() && head.back() == '/';
    if (selfClosing) head.pop_back();
    e.tag = head.substr(0, head.find_first_of(" \t\r\n"));
    if (e.tag.empty()) fail("empty tag name");
    if (selfClosing) return e;
    for (;;) {
      const auto lt = s_.find('<', pos_);
      if (lt == std::string::npos) fail("missing </" + e.tag + ">");
      e.text += s_.substr(pos_, lt - pos_);
      pos_ = lt;
      if (s_.compare(pos_, 4, "<!--") == 0) {
        skipMisc();
        continue;
      }
      if (s_.compare(pos_, 2, "</") == 0) {
        const auto gt = s_.find('>', pos_);
        const std::string name = s_.substr(pos_ + 2, gt == std::string::npos ? 0 : gt - pos_ - 2);
        if (gt == std::string::npos || name != e.tag)
          fail("</" + name + "> closes <" + e.tag + ">");
        pos_ = gt + 1;
        return e;
      }
      e.children.push_back(element());
    }
  }
  const std::string& s_;
  std::string src_;
  std::size_t pos_ = 0;
};

std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& what,
                            const std::string& src) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double x; in >> x;)
    v.push_back(x);
  if (v.size() != count || !in.eof())
    throw Error(src, what + " must hold " + std::to_string(count) + " numbers, got '" + text + "'");
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

Eigen::Matrix4d AnnotatedObject::pose() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = orientation.normalized().toRotationMatrix();
  m.topRightCorner<3, 1>() = position;
  return m;
}

std::vector<AnnotatedObject> readAnnotations(const std::string& path) {
  const auto bytes = readFileBytes(path);
  const std::string text(bytes.begin(), bytes.end());
  const Element root = XmlReader(text, path).document();
  if (root.tag != "scene")
    throw Error(path, "annotation root element is <" + root.tag + ">, expected <scene>");
  std::vector<AnnotatedObject> out;
  for (std::size_t i = 0; i < root.children.size(); ++i) {
    const Element& obj = root.children[i];
    const std::string where = "object " + std::to_string(i);
    if (obj.tag != "obj") throw Error(path, where + " is <" + obj.tag + ">, expected <obj>");
    if (obj.children.size() < 5)
      throw Error(path, where + " needs obj_id, obj_name, obj_path, pos_in_world, ori_in_world");
    AnnotatedObject a;
    const auto id = numbers(obj.children[0].text, 1, where + " obj_id", path);
    a.objId = static_cast<int>(id[0]);
    if (a.objId < 0 || a.objId != id[0])
      throw Error(path, where + " obj_id must be a 0-based integer");
    a.name = trim(obj.children[1].text);
    a.path = trim(obj.children[2].text);
    const auto p = numbers(obj.children[3].text, 3, where + " pos_in_world", path);
    a.position = {p[0], p[1], p[2]};
    const auto q = numbers(obj.children[4].text, 4, where + " ori_in_world", path);
    a.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (a.orientation.norm() < 0.5)
      throw Error(path, where + " ori_in_world is not a unit quaternion");
    out.push_back(a);
  }
  return out;
}

void writeAnnotations(const std::string& path, const std::vector<AnnotatedObject>& objects) {
  std::string out = "<?xml version=\"1.0\" ?>\n<scene>\n";
  char buf[256];
  for (const auto& o : objects) {
    Eigen::Quaterniond q = o.orientation.normalized();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation, w ≥ 0 like transforms3d output
    out += "  <obj>\n";
    out += "    <obj_id>" + std::to_string(o.objId) + "</obj_id>\n";
    out += "    <obj_name>" + o.name + "</obj_name>\n";
    out += "    <obj_path>" + o.path + "</obj_path>\n";
    std::snprintf(buf, sizeof buf, "    <pos_in_world>%.4f %.4f %.4f</pos_in_world>\n",
                  o.position.x(), o.position.y(), o.position.z());
    out += buf;
    std::snprintf(buf, sizeof buf, "    <ori_in_world>%.4f %.4f %.4f %.4f</ori_in_world>\n", q.w(),
                  q.x(), q.y(), q.z());
    out += buf;
    out += "  </obj>\n";
  }
  out += "</scene>\n";
  writeFileAtomic(path, out);
}

}  // namespace graspscope::io
