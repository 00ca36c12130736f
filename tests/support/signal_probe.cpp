// A test program: writes an output the way the tools do and is ended by a signal in the middle, so the CLI tests can
// check that no temporary is left behind and the old file is untouched (io/signal_cleanup.hpp).
//   vrg_signal_probe atomic SIGNAL FILE   signal while write_file_atomically writes FILE (1 MiB written so far)
//   vrg_signal_probe batch SIGNAL FILE    signal after an OutputBatch has written FILE and FILE.2, before commit
//   vrg_signal_probe defer SIGNAL FILE    signal while DeferSignals holds it: FILE is still written, then the
//                                         signal ends the process
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/output_batch.hpp"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const std::string mode = argv[1], file = argv[3];
  const int sig = std::atoi(argv[2]);
  const std::string bytes(1 << 20, 'x');
  if (mode == "atomic") {
    vrg::io::write_file_atomically(file, [&](const std::string& temp) {
      vrg::io::write_bytes_to(temp, bytes, file);
      std::raise(sig);
    });
  } else if (mode == "batch") {
    vrg::io::OutputBatch batch;
    batch.add(file, bytes);
    batch.add(file + ".2", bytes);
    std::raise(sig);
    batch.commit();
  } else if (mode == "defer") {
    const vrg::io::DeferSignals hold;
    std::raise(sig);
    std::ofstream(file) << "still running";
  } else {
    return 2;
  }
  return 0;  // the signal should have ended the process before this
}
