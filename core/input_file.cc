#include "core/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace mcsp {

void CheckInputFile(const std::string& path, std::int64_t max_bytes, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError(path + ": cannot open " + what + " file: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)                          ? "a directory"
                       : S_ISFIFO(st.st_mode)                       ? "a pipe"
                       : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                                                                    : "not a regular file";
    throw InputError(path + ": is " + kind + ", not a " + what + " file");
  }
  if (st.st_size > max_bytes) {
    throw InputError(path + ": " + what + " file of " + std::to_string(st.st_size) +
                     " bytes, more than the " + std::to_string(max_bytes) + " bytes accepted");
  }
}

std::string ReadInputFile(const std::string& path, std::int64_t max_bytes,
                          const std::string& what) {
  CheckInputFile(path, max_bytes, what);
  std::ifstream in(path, std::ios::binary);
  MCSP_THROW_UNLESS(in.good(), path + ": cannot open " + what + " file");
  // Read at most one byte more than allowed, so a file that grew after the check is caught.
  std::string bytes(static_cast<size_t>(max_bytes) + 1 > (size_t{1} << 20)
                        ? size_t{1} << 20
                        : static_cast<size_t>(max_bytes) + 1,
                    '\0');
  std::string out;
  while (in) {
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.append(bytes.data(), static_cast<size_t>(in.gcount()));
    MCSP_THROW_UNLESS(static_cast<std::int64_t>(out.size()) <= max_bytes,
                      path + ": " + what + " file of more than the " + std::to_string(max_bytes) +
                          " bytes accepted");
  }
  MCSP_THROW_UNLESS(!in.bad(), path + ": cannot read " + what + " file");
  return out;
}

}  // namespace mcsp
