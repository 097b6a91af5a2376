// The libFuzzer driver's contract without libFuzzer: runs LLVMFuzzerTestOneInput once on every file
// named on the command line (a folder stands for the files in it, sorted). Options ("-runs=0", as
// CTest passes them to libFuzzer builds) are ignored. Exits non-zero when no input was found, so an
// empty or mistyped corpus cannot pass as a test.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
    std::vector<std::filesystem::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind('-', 0) == 0) continue;
        if (std::filesystem::is_directory(arg)) {
            std::vector<std::filesystem::path> files;
            for (const auto& entry : std::filesystem::directory_iterator(arg))
                if (entry.is_regular_file()) files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            inputs.insert(inputs.end(), files.begin(), files.end());
        } else if (std::filesystem::is_regular_file(arg)) {
            inputs.emplace_back(arg);
        } else {
            std::cerr << argv[0] << ": " << arg << ": no such file or folder\n";
            return 2;
        }
    }
    if (inputs.empty()) {
        std::cerr << argv[0] << ": no inputs given\n";
        return 2;
    }
    for (const auto& path : inputs) {
        std::cout << "Running: " << path.string() << std::endl;  // flushed: a crash names its input
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::cout << "Replayed " << inputs.size() << " inputs without a crash\n";
    return 0;
}
