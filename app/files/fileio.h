// Files on disk, written whole or not at all: atomic replacement (a temporary file, then a
// rename), writes under the first free name of a pattern (never overwriting), whole-file reads, and
// checking that a destination takes new files. Through app/platform/platform.h; no OpenGL, no PNG (the
// images are image.h's). Used by both programs, asst4-compare and the grader.
#pragma once

#include <cstddef>
#include <string>

// All functions below report failure by throwing std::runtime_error whose message
// names the file and the reason.

// Writes `contents` to a new temporary file in the same directory as `path`, flushes
// it to disk and renames it over `path` (rename(2); MoveFileExW on Windows): afterwards `path` holds either the whole
// new contents or, on failure, whatever it held before. No temporary file is left
// behind on failure. The file gets the usual permissions (0666 minus the umask).
// Message on failure: "cannot write 'path': <OS error>".
// With FileSync::NoWait the fsync is skipped: every reader still sees the whole file or the old
// one, but a power cut soon after may lose it. For logs a rerun recreates (the batch's
// stdout.txt and stderr.txt), where the fsync (~4 ms here) would cost more than the run.
enum class FileSync { ToDisk, NoWait };
void writeFileAtomic(const std::string& path, const std::string& contents, FileSync sync = FileSync::ToDisk);

// Whether this process's FileSync::ToDisk writes wait for the disk (true unless set otherwise). A
// batch (front/headless/batch.h) sets false while it runs: its outputs are a run's, which a rerun makes
// again and the grader reads at once, and their fsyncs (144 in a grade's checks, 0.77 s of waiting
// on machine A, bench/README.md) cost more than its scripts. Every write is still whole or absent.
// Returns the setting before.
bool setOutputsWaitForDisk(bool wait);

// The whole of the file at `path` ("-": standard input), as bytes. Message on failure:
// "cannot read <what> 'path': <OS error>", or "...: it is a directory". A read that a signal
// interrupts is retried, unless `stop` says otherwise (then "...: Interrupted system call").
std::string readWholeFile(const std::string& path, const std::string& what = "file", bool (*stop)() = nullptr);

// writeFileAtomic for bytes, with `failure` starting each message ("cannot write screenshot 'x.png'").
void writeBytesAtomic(const std::string& path, const unsigned char* data, std::size_t size, const std::string& failure,
                      FileSync sync = FileSync::ToDisk);

// Writes `contents` under the first free name produced by `pattern`, which must contain exactly
// one integer conversion (%d, optionally with a zero flag and width, e.g. "pose-%04d.json"; "%%" is
// a literal '%') in its file-name part. Numbers are tried from 0 upwards. An existing file is never
// overwritten, even if another process creates the same name concurrently: the contents are
// written to a temporary file, then hard-linked (link(2), CreateHardLinkW) to the candidate name
// (which fails if the name is taken, and the next number is tried); the temporary is removed in
// all cases. Needs a filesystem with hard links (not FAT). Returns the path written. `what` names
// the kind of file in messages ("cannot write pose file 'pose-0000.json': ...").
std::string writeFileNoOverwrite(const std::string& pattern, const std::string& contents, const std::string& what);
// The same for bytes.
std::string writeBytesNoOverwrite(const std::string& pattern, const unsigned char* data, std::size_t size,
                                  const std::string& what);
// The name pattern gives for number 0 (for messages before a write); throws as the writes do for a
// bad pattern.
std::string firstPatternName(const std::string& pattern);

// Throws unless a file can be created at path: its folder exists, is a folder and is writable (a
// temporary file is created there and removed), and path itself is not a folder. For checking
// output paths before a run, so that its end is not lost. Message: "cannot write 'x/y.json': ...".
void checkWritableDestination(const std::string& path);
