#include "renderer/core/digest.h"

#include <elf.h>
#include <link.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace mapray {

Digest& Digest::add(std::string_view text) {
  for (const char c : text) {
    state_ ^= static_cast<unsigned char>(c);
    state_ *= 1099511628211ull;
  }
  state_ ^= 0xffu;
  state_ *= 1099511628211ull;
  return *this;
}

std::string Digest::hex() const {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(state_));
  return text;
}

namespace {

// The GNU build ID among the notes in [p, end) (entries padded to `align`), or "".
std::string build_id_note(const char* p, const char* end, size_t align) {
  const auto padded = [align](size_t n) { return (n + align - 1) & ~(align - 1); };
  while (p + sizeof(ElfW(Nhdr)) <= end) {
    const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
    const char* name = p + sizeof(ElfW(Nhdr));
    const char* desc = name + padded(note->n_namesz);
    if (desc + note->n_descsz > end) break;
    if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0)
      return std::string(desc, note->n_descsz);
    p = desc + padded(note->n_descsz);
  }
  return "";
}

// The GNU build ID of the running executable (a hash of the linked output that the linker
// writes into a note, on by default with Debian's toolchain), or "" when it has none.
std::string linker_build_id() {
  std::string id;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        auto& found = *static_cast<std::string*>(data);
        for (int i = 0; i < info->dlpi_phnum && found.empty(); ++i) {
          const ElfW(Phdr)& segment = info->dlpi_phdr[i];
          if (segment.p_type != PT_NOTE) continue;
          const char* notes = reinterpret_cast<const char*>(info->dlpi_addr + segment.p_vaddr);
          found = build_id_note(notes, notes + segment.p_memsz, segment.p_align == 8 ? 8 : 4);
        }
        return 1;  // the first object is the executable: look no further
      },
      &id);
  return id;
}

}  // namespace

const std::string& build_digest() {
  static const std::string digest = [] {
    // The build ID costs nothing; hashing the file would take 2 s for a sanitizer build.
    if (const std::string id = linker_build_id(); !id.empty())
      return Digest().add(kMaprayVersion).add("build-id").add(id).hex();
    std::ifstream exe("/proc/self/exe", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(exe)),
                            std::istreambuf_iterator<char>());
    // Without /proc the version alone tells builds apart.
    return Digest().add(kMaprayVersion).add(bytes).hex();
  }();
  return digest;
}

}  // namespace mapray
