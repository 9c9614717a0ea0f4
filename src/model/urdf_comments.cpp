// The ASSUMED and INFERRED marks of a URDF's comments (urdf_comments.hpp), read from tinyxml2's comment nodes.
#include <kuka_kdl/model/urdf_comments.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace kuka_kdl::model {

namespace {

bool isSpace(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

// The text of a comment with its whitespace collapsed.
std::string collapsed(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (isSpace(c) && (out.empty() || out.back() == ' ')) continue;
    out += isSpace(c) ? ' ' : c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// The sentence of \p comment that holds \p at: from after the last ". " (any white space after the full stop)
// or ";" before it to the next, whitespace collapsed.
std::string sentenceAt(const std::string& comment, std::size_t at) {
  const auto ends = [&](std::size_t i) {
    return comment[i] == ';' || (comment[i] == '.' && (i + 1 == comment.size() || isSpace(comment[i + 1])));
  };
  std::size_t begin = 0;
  for (std::size_t i = 0; i < at; ++i)
    if (ends(i)) begin = i + 1;
  std::size_t end = comment.size();
  for (std::size_t i = at; i < comment.size(); ++i)
    if (ends(i)) {
      end = i + 1;
      break;
    }
  return collapsed(comment.substr(begin, end - begin));
}

// The word before \p at in \p text (letters only), lower case.
std::string wordBefore(const std::string& text, std::size_t at) {
  std::size_t end = at;
  while (end > 0 && isSpace(text[end - 1])) --end;
  std::size_t begin = end;
  while (begin > 0 && std::isalpha(static_cast<unsigned char>(text[begin - 1]))) --begin;
  std::string w = text.substr(begin, end - begin);
  for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return w;
}

// The first ASSUMED or INFERRED in \p comment from \p from on.
std::size_t nextMark(const std::string& comment, std::size_t from) {
  return std::min(comment.find("ASSUMED", from), comment.find("INFERRED", from));
}

// The name of the <joint> element that holds \p node, or empty.
std::string enclosingJoint(const tinyxml2::XMLNode* node) {
  for (const tinyxml2::XMLNode* p = node->Parent(); p != nullptr; p = p->Parent())
    if (const tinyxml2::XMLElement* e = p->ToElement(); e != nullptr && std::strcmp(e->Name(), "joint") == 0) {
      const char* name = e->Attribute("name");
      return name != nullptr ? name : "";
    }
  return "";
}

void collect(const tinyxml2::XMLNode* node, std::vector<AssumedValue>& out) {
  for (const tinyxml2::XMLNode* n = node->FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const tinyxml2::XMLComment* c = n->ToComment()) {
      const std::string comment = c->Value() != nullptr ? c->Value() : "";
      for (std::size_t at = nextMark(comment, 0); at != std::string::npos; at = nextMark(comment, at + 1)) {
        AssumedValue v;
        v.joint = enclosingJoint(c);
        v.quantity = v.joint.empty() ? "" : wordBefore(comment, at);
        v.text = sentenceAt(comment, at);
        out.push_back(std::move(v));
      }
    }
    collect(n, out);
  }
}

}  // namespace

std::vector<AssumedValue> assumedValues(const std::string& urdf_text) {
  std::vector<AssumedValue> out;
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(urdf_text.data(), urdf_text.size()) != tinyxml2::XML_SUCCESS) return out;
  collect(&doc, out);
  return out;
}

}  // namespace kuka_kdl::model
