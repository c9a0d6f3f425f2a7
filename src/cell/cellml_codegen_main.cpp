// muscle-emg-cellml-codegen IN.cellml OUT.cpp [--name NAME] [--vm C/V] [--stimulus C/V]
//   [--output C/V]... [--entry-point SYMBOL] [--no-merge-exponentials]
// Writes the generated kernel source (see include/muscle_emg/cell/cellml_codegen.hpp); OUT.cpp
// is only rewritten when its text changes. Exit 2 with a located message for bad input.
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "muscle_emg/cell/cellml_codegen.hpp"
#include "muscle_emg/util/error.hpp"

int main(int argc, char** argv) {
  const char* usage =
      "usage: muscle-emg-cellml-codegen IN.cellml OUT.cpp [--name NAME] [--vm component/variable]\n"
      "       [--stimulus component/variable] [--output component/variable]... [--entry-point SYMBOL]\n"
      "       [--no-merge-exponentials]\n";
  std::string in, out;
  muscle_emg::CodegenOptions options;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::cerr << "error: " << a << " needs a value\n" << usage;
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--name")
      options.name = value();
    else if (a == "--vm")
      options.vm = value();
    else if (a == "--stimulus")
      options.stimulus = value();
    else if (a == "--output")
      options.outputs.push_back(value());
    else if (a == "--entry-point")
      options.entry_point = value();
    else if (a == "--no-merge-exponentials")
      options.merge_exponentials = false;
    else if (a.rfind("--", 0) == 0) {
      std::cerr << "error: unknown option " << a << "\n" << usage;
      return 2;
    } else if (in.empty())
      in = a;
    else if (out.empty())
      out = a;
    else {
      std::cerr << usage;
      return 2;
    }
  }
  if (in.empty() || out.empty()) {
    std::cerr << usage;
    return 2;
  }
  try {
    const std::string text = muscle_emg::generate_cell_kernel_source(in, options);
    std::ifstream old(out, std::ios::binary);
    std::ostringstream existing;
    existing << old.rdbuf();
    if (!old || existing.str() != text) {
      std::ofstream f(out + ".tmp", std::ios::binary);
      f << text;
      f.close();
      if (!f || std::rename((out + ".tmp").c_str(), out.c_str()) != 0) {
        std::cerr << "error: cannot write " << out << "\n";
        return 1;
      }
    }
    return 0;
  } catch (const muscle_emg::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
