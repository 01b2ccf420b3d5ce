// Linked into the CSV targets only. fccp's io::LineReader allocates a 48 MiB line buffer
// (3 blocks of 1 << 24 bytes) for every file it opens. Under AddressSanitizer each such
// allocation and free writes 6 MiB of shadow memory, about 45 ms per input: the CSV targets ran
// at 20 executions/s. Here operator new[] hands that one size out of a single buffer allocated
// once and kept, so each input costs what the parser does. The buffer stays an ASan heap block,
// so reads or writes past its end are still reported; what is lost is use-after-free and
// new/delete-mismatch detection for this one buffer (the readers never hold it beyond CsvRows).
#include <cstdlib>
#include <new>

namespace {
constexpr std::size_t kLineBufferBytes = std::size_t(3) << 24;  // csv.h: new char[3*block_len]
void* kept_buffer = nullptr;
bool kept_in_use = false;
}  // namespace

void* operator new[](std::size_t size) {
    if (size == kLineBufferBytes && !kept_in_use) {
        if (kept_buffer == nullptr) kept_buffer = std::malloc(size);
        if (kept_buffer != nullptr) {
            kept_in_use = true;
            return kept_buffer;
        }
    }
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
    throw std::bad_alloc();
}

void operator delete[](void* p) noexcept {
    if (p != nullptr && p == kept_buffer) {
        kept_in_use = false;
        return;
    }
    std::free(p);
}

void operator delete[](void* p, std::size_t) noexcept { operator delete[](p); }
