#include "sceam/server/bearer_auth.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace sceam::server {

bool ConstantTimeEquals(std::string_view a, std::string_view b) {
  // Walk the longer length so that a short guess takes as long as a long one; volatile
  // keeps the compiler from ending the loop at the first difference.
  const std::size_t n = std::max(a.size(), b.size());
  volatile unsigned char difference = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    difference = difference | static_cast<unsigned char>(x ^ y);
  }
  return difference == 0;
}

BearerAuth::BearerAuth(std::string token, bool protect_reads)
    : token_(std::move(token)), protect_reads_(protect_reads) {}

bool BearerAuth::Accepts(std::string_view header) const {
  if (!Enabled()) return true;
  constexpr std::string_view kScheme = "bearer ";
  if (header.size() < kScheme.size()) return false;
  for (std::size_t i = 0; i < kScheme.size(); ++i) {  // the scheme is case-insensitive
    if (std::tolower(static_cast<unsigned char>(header[i])) != kScheme[i]) return false;
  }
  std::string_view credentials = header.substr(kScheme.size());
  while (!credentials.empty() && credentials.front() == ' ') credentials.remove_prefix(1);
  while (!credentials.empty() && credentials.back() == ' ') credentials.remove_suffix(1);
  return ConstantTimeEquals(credentials, token_);
}

}  // namespace sceam::server
