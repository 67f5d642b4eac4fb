// A whole file mapped read-only into memory (mmap), so that readers look at its bytes in place instead of copying
// them into buffers. An empty file maps to an empty view.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace magav::io {

class MappedFile {
 public:
  // nullopt + *error (one line) if the file cannot be opened, is not a regular file, or cannot be mapped.
  static std::optional<MappedFile> Open(const std::string& path, std::string* error);

  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  std::span<const uint8_t> bytes() const { return {data_, size_}; }
  size_t size() const { return size_; }

  // Tells the kernel that [offset, offset + length) has been read and may be dropped from the page cache of this
  // process (keeps the resident set bounded when a huge file is streamed once).
  void Release(size_t offset, size_t length) const;

 private:
  MappedFile(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace magav::io
