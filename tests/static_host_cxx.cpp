// A C++ program that links libskinforge.a statically (tests/test_install.sh)
// and instantiates the standard library templates the library's C++
// bridges use too (std::shared_ptr, std::vector<std::string>): its copies
// and the library's private ones must both survive the link.
#include <skinforge.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

int main()
{
    std::vector<std::string> names;
    for (int i = 0; i < 100; i++)
        names.emplace_back(std::to_string(i));
    std::shared_ptr<int> count = std::make_shared<int>(static_cast<int>(names.size()));
    std::printf("static C++ %s, %d names\n", sf_version(), *count);
    return sf_version_number() == SF_VERSION_NUMBER && *count == 100 ? 0 : 1;
}
