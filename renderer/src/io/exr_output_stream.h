// OpenEXR's output stream over an OutputFile (output_file.h), so that a failed write of an EXR
// reports the OS's reason and names the output the user asked for. Private to renderer/io.
#pragma once

#include <ImfIO.h>

#include <cstdint>
#include <string>

#include "output_file.h"

namespace tessera {

class ExrOutputStream : public Imf::OStream {
 public:
  ExrOutputStream(OutputFile& file, const std::string& name)
      : Imf::OStream(name.c_str()), file_(file) {}
  void write(const char c[], int n) override { file_.write(c, static_cast<std::size_t>(n)); }
  uint64_t tellp() override { return file_.position(); }
  void seekp(uint64_t pos) override { file_.seek(pos); }

 private:
  OutputFile& file_;
};

}  // namespace tessera
