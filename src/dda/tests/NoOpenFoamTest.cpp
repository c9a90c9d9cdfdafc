// The dependency arrow points one way (style.md): no OpenFOAM header in src/dda.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

TEST(Library, IncludesNoOpenFoamHeader)
{
    namespace fs = std::filesystem;
    const fs::path root = fs::path(DDA_SCENES_DIR).parent_path();
    int files = 0;
    for (const char* sub : {"include", "src"})
        for (const auto& entry : fs::recursive_directory_iterator(root/sub))
        {
            if (!entry.is_regular_file()) continue;
            ++files;
            std::ifstream in(entry.path());
            int lineNo = 0;
            for (std::string line; std::getline(in, line);)
            {
                ++lineNo;
                if (line.find("#include") == std::string::npos) continue;
                const bool foam = line.find("fvCFD.H") != std::string::npos
                               || line.find("OpenFOAM") != std::string::npos
                               || line.find("fvMesh.H") != std::string::npos
                               || line.find("dictionary.H") != std::string::npos
                               || line.find("volFields.H") != std::string::npos;
                EXPECT_FALSE(foam) << entry.path() << ":" << lineNo << ": " << line;
            }
        }
    EXPECT_GT(files, 10);
}
