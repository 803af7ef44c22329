#pragma once
// Text made safe for XML and HTML (an attribute value or an element's text).
#include <string>

namespace forcegrid {

//! s with &, <, > and " written as entities.
inline std::string markup_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace forcegrid
