// Writing an output file so that an existing file is never left half-written: the data goes
// to a temporary file ".<stem>.tmp-<pid><ext>" in the same directory, which is renamed over
// the target only on success. Temporary files never pile up: a failed write removes its own,
// a signal handler can remove the ones in progress (removeTemporaryFilesInProgress), and one
// left by a process that no longer exists (killed with SIGKILL, say) is removed the next time
// the same output is written. Every failure is an InputError with the OS's reason.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace tessera {

// Calls write(tempPath); on success renames tempPath to path, otherwise removes tempPath and
// rethrows. The temporary name keeps the target's extension (writers pick formats by it).
void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// writeAtomically with `bytes` as the file's content, written with POSIX calls (so that a full
// disk says "No space left on device") and flushed to the disk before the rename.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Throws InputError("<path>: <reason>") unless writeAtomically could write `path`: it does not
// name a directory, and its directory (the current one when it has none) exists and may be
// written. For checking every output of a command before its work starts.
void checkOutputPath(const std::string& path);

// Removes the temporary files writeAtomically is writing now, if any. Async-signal-safe: for a
// signal handler about to _exit.
void removeTemporaryFilesInProgress() noexcept;

}  // namespace tessera
