# cmake -DINPUT=file -DOUTPUT=file.cpp -DFUNCTION=Name -DNAMESPACE=ns -P embed_file.cmake
# Writes a .cpp defining `std::string_view ns::Name()` that returns the input's bytes.
file(READ "${INPUT}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${content}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by embed_file.cmake; do not edit.\n"
  "#include <string_view>\n"
  "namespace ${NAMESPACE} {\n"
  "namespace { constexpr char kBytes[] = {${bytes} 0}; }\n"
  "std::string_view ${FUNCTION}() { return {kBytes, sizeof(kBytes) - 1}; }\n"
  "}  // namespace ${NAMESPACE}\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
