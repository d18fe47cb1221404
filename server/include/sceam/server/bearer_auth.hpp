#pragma once

#include <string>
#include <string_view>

namespace sceam::server {

// RFC 6750 bearer tokens. Without a token every request is allowed. With one, mutating
// requests (and reads too when protect_reads) must carry `Authorization: Bearer <token>`.
// The comparison takes the same time wherever the first wrong byte is, so response times
// do not leak the token.
class BearerAuth {
 public:
  BearerAuth(std::string token, bool protect_reads);

  bool Enabled() const { return !token_.empty(); }
  bool Required(bool mutating) const { return Enabled() && (mutating || protect_reads_); }
  bool Accepts(std::string_view authorization_header) const;

 private:
  std::string token_;
  bool protect_reads_;
};

// Equality of two byte strings in time that depends only on their lengths.
bool ConstantTimeEquals(std::string_view a, std::string_view b);

}  // namespace sceam::server
