#include "springopt/csv.hpp"

#include "springopt/text.hpp"

namespace springopt {
namespace {

std::string shown(const std::string& s) { return json_quoted_text(s); }

std::string joined(const std::string& where, const std::vector<CsvIssue>& issues, std::size_t total) {
  std::string out;
  for (const CsvIssue& i : issues) out += (out.empty() ? "" : "\n") + format_issue(where, i);
  if (total > issues.size())
    out += "\n" + where + ": " + std::to_string(total) + " errors in all, the first " + std::to_string(issues.size()) +
           " shown";
  return out;
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

std::string format_issue(const std::string& where, const CsvIssue& i) {
  std::string s = where;
  if (i.row > 0) {
    s += ": row " + std::to_string(i.row);
    if (i.header && i.column.empty() && i.field == 0) s += " (header)";
    if (!i.column.empty()) s += ", column " + i.column;
    else if (i.field > 0) s += ", field " + std::to_string(i.field);
  }
  if (i.value) s += ": value " + shown(*i.value);
  return s + ": " + i.rule;
}

CsvError::CsvError(const std::string& where, std::vector<CsvIssue> issues, std::size_t total)
    : InputError(joined(where, issues, total)), issues_(std::move(issues)), total_(total) {}

void IssueList::add(CsvIssue issue) {
  if (kept_.size() < limit_) kept_.push_back(std::move(issue));
  ++total_;
}

void IssueList::throw_if_any(const std::string& where) const {
  if (total_ > 0) throw CsvError(where, kept_, total_);
}

char detect_delimiter(std::string_view line) {
  std::size_t comma = 0, semicolon = 0, tab = 0;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    comma += c == ',';
    semicolon += c == ';';
    tab += c == '\t';
  }
  if (semicolon > comma && semicolon >= tab) return ';';
  if (tab > comma && tab > semicolon) return '\t';
  return ',';
}

CsvTable read_csv(std::string_view text, char delimiter, IssueList* issues) {
  CsvTable table;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t size = text.size();
  std::size_t pos = 0;
  int line = 1;
  // A line ends at LF, CRLF or a lone CR.
  const auto at_line_end = [&](std::size_t p) { return p >= size || text[p] == '\n' || text[p] == '\r'; };
  const auto skip_line_end = [&]() {  // precondition: at_line_end(pos)
    if (pos >= size) return;
    if (text[pos] == '\r' && pos + 1 < size && text[pos + 1] == '\n') ++pos;
    ++pos;
    ++line;
  };
  const auto skip_rest_of_line = [&]() {
    while (!at_line_end(pos)) ++pos;
    skip_line_end();
  };
  char delim = delimiter;
  while (pos < size) {
    std::size_t p = pos;
    while (p < size && is_blank(text[p])) ++p;
    if (at_line_end(p) || text[pos] == '#') {  // blank or comment line
      skip_rest_of_line();
      continue;
    }
    if (delim == 0) {
      std::size_t e = pos;
      while (!at_line_end(e)) ++e;
      delim = detect_delimiter(text.substr(pos, e - pos));
    }
    CsvRecord rec;
    rec.line = line;
    bool bad = false;
    for (;;) {  // one field per pass
      const int field_no = static_cast<int>(rec.fields.size()) + 1;
      std::size_t q = pos;
      while (q < size && is_blank(text[q]) && text[q] != delim) ++q;
      std::string value;
      if (q < size && text[q] == '"') {
        pos = q + 1;
        bool closed = false;
        while (pos < size) {
          const std::size_t next = text.find('"', pos);
          const std::size_t stop = next == std::string_view::npos ? size : next;
          for (std::size_t k = pos; k < stop; ++k)  // count the line ends inside the field
            if (text[k] == '\n' || (text[k] == '\r' && (k + 1 >= size || text[k + 1] != '\n'))) ++line;
          value.append(text.data() + pos, stop - pos);
          pos = stop;
          if (pos >= size) break;
          ++pos;  // the quote
          if (pos < size && text[pos] == '"') {
            value += '"';
            ++pos;
            continue;
          }
          closed = true;
          break;
        }
        if (!closed) {
          issues->add({rec.line, "", field_no, std::nullopt,
                       "unterminated quoted field (a field that opens with \" must close with \")"});
          table.delimiter = delim == 0 ? ',' : delim;
          return table;
        }
        while (pos < size && is_blank(text[pos]) && text[pos] != delim) ++pos;
        if (!(at_line_end(pos) || text[pos] == delim)) {
          issues->add({rec.line, "", field_no, value,
                       "text after the closing quote (a quote inside a quoted field is written \"\")"});
          bad = true;
          skip_rest_of_line();
          break;
        }
      } else {
        std::size_t e = pos;
        while (!at_line_end(e) && text[e] != delim) ++e;
        std::size_t b = pos, t = e;
        while (b < t && is_blank(text[b])) ++b;
        while (t > b && is_blank(text[t - 1])) --t;
        value.assign(text.data() + b, t - b);
        pos = e;
        if (value.find('"') != std::string::npos && !bad) {
          issues->add({rec.line, "", field_no, value,
                       "a quote may only appear in a quoted field (write \"...\"\"...\")"});
          bad = true;
        }
      }
      rec.fields.push_back(std::move(value));
      if (pos < size && text[pos] == delim) {
        ++pos;
        continue;
      }
      skip_line_end();
      break;
    }
    if (!bad) table.records.push_back(std::move(rec));
  }
  table.delimiter = delim == 0 ? ',' : delim;
  return table;
}

bool valid_utf8(std::string_view s, std::size_t* bad) {
  const auto* u = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = u[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;  // no surrogates
    else if (c >= 0xEE && c <= 0xEF) len = 3;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;  // ≤ U+10FFFF
    bool ok = len > 0 && i + len <= n && u[i + 1] >= lo && u[i + 1] <= hi;
    for (std::size_t k = 2; ok && k < len; ++k) ok = u[i + k] >= 0x80 && u[i + k] <= 0xBF;
    if (!ok) {
      if (bad) *bad = i;
      return false;
    }
    i += len;
  }
  return true;
}

}  // namespace springopt
