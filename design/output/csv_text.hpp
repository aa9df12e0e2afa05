// The bulk of a run's text output, its time histories (1.6 MB a curve entry), written with
// the same digits as printf's "%.Nf" and "%.Ne" (output/rounded_digits.hpp): 20 ns a number
// against 60 for std::to_chars with a precision and three times that for fmt's.
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <utility>

#include "output/rounded_digits.hpp"

namespace truckopt {

// A text as one CSV field: quoted, its quotes doubled, when it holds a comma or a quote.
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

class CsvText {
 public:
  // `expected_size`: about the whole text's, so that it is allocated once and not
  // copied as it grows.
  CsvText(std::string header, std::size_t expected_size) : text_(std::move(header)) { text_.reserve(expected_size); }

  CsvText& fixed(double v, int digits) { return number(v, std::chars_format::fixed, digits); }
  CsvText& scientific(double v, int digits) { return number(v, std::chars_format::scientific, digits); }
  CsvText& field(std::string_view s) {
    separate();
    text_ += s;
    return *this;
  }
  void end_row() {
    text_ += '\n';
    row_started_ = false;
  }
  std::string take() { return std::move(text_); }
  void reserve(std::size_t size) { text_.reserve(size); }
  // Between rows: the text so far, and dropping it (the room stays).
  std::string_view text() const { return text_; }
  void clear() { text_.clear(); }

 private:
  void separate() {
    if (row_started_) text_ += ',';
    row_started_ = true;
  }
  CsvText& number(double v, std::chars_format format, int digits) {
    separate();
    char buffer[400];  // fixed format of 1e308 with its digits
    const std::to_chars_result r = to_chars_rounded(buffer, buffer + sizeof buffer, v, format, digits);
    text_.append(buffer, r.ptr);
    return *this;
  }

  std::string text_;
  bool row_started_ = false;
};

}  // namespace truckopt
