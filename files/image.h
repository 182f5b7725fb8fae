// Screenshots and files on disk: PNG read/write (libpng), whole-file reads and atomic file
// replacement (through platform/platform.h). No OpenGL: the read-back of a frame is glsupport.h's
// readFramebuffer. Used by the window and headless programs, asst4-compare and the grader.
#pragma once

#include <string>
#include <vector>

// An 8-bit RGB image. Rows are stored top row first, 3 bytes per pixel, no padding:
// rgb.size() == width * height * 3 for any valid image.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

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

// The whole of the file at `path` ("-": standard input), as bytes. Message on failure:
// "cannot read <what> 'path': <OS error>", or "...: it is a directory". A read that a signal
// interrupts is retried, unless `stop` says otherwise (then "...: Interrupted system call").
std::string readWholeFile(const std::string& path, const std::string& what = "file", bool (*stop)() = nullptr);

// Encodes `img` as an 8-bit RGB PNG and writes it to `path` like writeFileAtomic.
// Message on failure, e.g.: "cannot write screenshot 'x/y.png': No such file or directory".
void writePngAtomic(const std::string& path, const Image& img);

// Writes `img` as a PNG under the first free name produced by `pattern`, which must
// contain exactly one integer conversion (%d, optionally with a zero flag and width,
// e.g. "shots/screenshot-%04d.png"; "%%" is a literal '%') in its file-name part.
// Numbers are tried from 0 upwards. An existing file is never overwritten, even if
// another process creates the same name concurrently: the PNG is written to a
// temporary file, then hard-linked (link(2), CreateHardLinkW) to the candidate name (which fails if the name is
// taken, and the next number is tried); the temporary is removed in all cases.
// Needs a filesystem with hard links (not FAT). Returns the path written.
std::string writePngNoOverwrite(const std::string& pattern, const Image& img);

// The same for any contents, e.g. "pose-%04d.json"; `what` names the kind of file in messages
// ("cannot write pose file 'pose-0000.json': ...").
std::string writeFileNoOverwrite(const std::string& pattern, const std::string& contents, const std::string& what);

// Throws unless a file can be created at path: its folder exists, is a folder and is writable (a
// temporary file is created there and removed), and path itself is not a folder. For checking
// output paths before a run, so that its end is not lost. Message: "cannot write 'x/y.json': ...".
void checkWritableDestination(const std::string& path);

// Whether path ends in .png (any case): screenshots are PNG files, and a name saying otherwise
// would mislead whoever opens them.
bool hasPngExtension(const std::string& path);

// Reads a PNG into 8-bit RGB: palette and grey images are expanded, 16-bit samples reduced to
// 8 (as sRGB unless a gAMA chunk says otherwise), alpha is dropped (not composited). Throws
// naming the path on any error.
Image readPng(const std::string& path);
