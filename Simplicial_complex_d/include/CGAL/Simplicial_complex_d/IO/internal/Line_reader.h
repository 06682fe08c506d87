// Copyright (c) 2026 The Manifold Reconstruction contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Line-by-line tokenizer shared by the text readers: strips '#' comments,
// skips blank lines, counts lines for messages, and parses numbers strictly
// and independently of the locale (std::from_chars).

#ifndef CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_LINE_READER_H
#define CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_LINE_READER_H

#include <CGAL/Simplicial_complex_d/IO/Read_error.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Simplicial_complex_d {
namespace IO {
namespace internal {

// A token as it may be shown in a message: at most 24 characters, bytes
// that are not printable ASCII written as \xNN.
inline std::string quote_token(std::string_view token)
{
  std::string out = "'";
  std::size_t shown = 0;
  for(unsigned char c : token) {
    if(shown++ == 24) { out += "..."; break; }
    if(c >= 32 && c < 127) out += char(c);
    else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", unsigned(c));
      out += hex;
    }
  }
  return out + "'";
}

class Line_reader
{
public:
  // With `commas_separate`, ',' and ';' separate tokens like white space;
  // without `hash_comments`, '#' is an ordinary character (PLY has no such
  // comments, and CGAL's PLY reader must see the same header as our check).
  Line_reader(std::istream& in, std::string file, bool commas_separate = false, bool hash_comments = true)
    : in_(in), file_(std::move(file)), commas_(commas_separate), hash_comments_(hash_comments) {}

  // Moves to the next line holding a token; false at the end of the input.
  bool next()
  {
    while(std::getline(in_, line_)) {
      ++number_;
      split();
      if(!tokens_.empty()) return true;
    }
    tokens_.clear();
    at_end_ = true;
    return false;
  }

  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t line_number() const { return number_; }
  const std::string& file() const { return file_; }
  bool at_end() const { return at_end_; }

  [[noreturn]] void fail(const std::string& message) const { throw Read_error(file_, number_, message); }
  [[noreturn]] void fail_file(const std::string& message) const { throw Read_error(file_, 0, message); }

  static bool is_number(std::string_view t)
  {
    double x;
    return parse(t, x);
  }

  // Token `i` of the line as a finite coordinate.
  double coordinate(std::size_t i) const
  {
    double x;
    if(!parse(tokens_[i], x)) fail("expected a number, found " + quote_token(tokens_[i]));
    if(!std::isfinite(x)) {
      bool written_as_digits = tokens_[i].find_first_of("0123456789") != std::string_view::npos;
      fail("coordinate " + quote_token(tokens_[i]) + (written_as_digits ? " overflows a double" : " is not finite"));
    }
    return x;
  }

  // Token `i` as a count in [0, limit]; `what` names it in messages.
  std::uint64_t count(std::size_t i, const std::string& what, std::uint64_t limit) const
  {
    std::string_view t = tokens_[i];
    std::uint64_t n = 0;
    if(!t.empty() && t[0] == '-' && is_number(t)) fail(what + " must not be negative, found " + quote_token(t));
    auto r = std::from_chars(t.data(), t.data() + t.size(), n);
    if(r.ec == std::errc::result_out_of_range) fail(what + " " + quote_token(t) + " is too large");
    if(r.ec != std::errc() || r.ptr != t.data() + t.size())
      fail("expected " + what + " (a whole number), found " + quote_token(t));
    if(n > limit) fail(what + " " + std::to_string(n) + " is too large (at most " + std::to_string(limit) + ")");
    return n;
  }

private:
  // Strict parse of a whole token; accepts a leading '+', nan and inf
  // (rejected later as not finite), and reads underflowing values as zero.
  static bool parse(std::string_view t, double& x)
  {
    if(!t.empty() && t[0] == '+') t.remove_prefix(1);
    if(t.empty() || t[0] == '+') return false;
    auto r = std::from_chars(t.data(), t.data() + t.size(), x);
    if(r.ptr != t.data() + t.size()) return false;
    if(r.ec == std::errc::result_out_of_range) {
      // from_chars leaves x untouched: tell overflow from underflow by the exponent's sign.
      std::size_t e = t.find_first_of("eE");
      if(e == std::string_view::npos || e + 1 >= t.size() || t[e + 1] != '-') {
        x = std::numeric_limits<double>::infinity();
        return true;
      }
      x = t[0] == '-' ? -0.0 : 0.0;
      return true;
    }
    return r.ec == std::errc();
  }

  void split()
  {
    tokens_.clear();
    std::string_view s(line_);
    std::size_t hash = hash_comments_ ? s.find('#') : std::string_view::npos;
    if(hash != std::string_view::npos) s = s.substr(0, hash);
    std::size_t i = 0;
    while(i < s.size()) {
      while(i < s.size() && separator(s[i])) ++i;
      std::size_t start = i;
      while(i < s.size() && !separator(s[i])) ++i;
      if(i > start) tokens_.push_back(s.substr(start, i - start));
    }
  }

  bool separator(char c) const
  {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || (commas_ && (c == ',' || c == ';'));
  }

  std::istream& in_;
  std::string file_;
  bool commas_;
  bool hash_comments_;
  std::string line_;
  std::vector<std::string_view> tokens_;
  std::size_t number_ = 0;
  bool at_end_ = false;
};

} // namespace internal
} // namespace IO
} // namespace Simplicial_complex_d
} // namespace CGAL

#endif // CGAL_SIMPLICIAL_COMPLEX_D_IO_INTERNAL_LINE_READER_H
