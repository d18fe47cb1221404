#pragma once

#include <string>
#include <vector>

namespace sceam::server {

// One part of a multipart/form-data body.
struct FormPart {
  std::string name;
  std::string filename;
  std::string content_type;
  std::string content;
};

// A request body as read by the HTTP layer (bounded in size): its media type (lower
// case, parameters dropped), and either the bytes or, for multipart/form-data, the parts.
struct RequestBody {
  std::string media_type;
  std::string bytes;
  std::vector<FormPart> parts;

  const FormPart* Part(const std::string& name) const {
    for (const FormPart& part : parts) {
      if (part.name == name) return &part;
    }
    return nullptr;
  }
};

}  // namespace sceam::server
