// A seeded random-mutation driver for the fuzz targets when they are built without libFuzzer
// (gcc builds, ctest smoke runs). It understands the libFuzzer options the scripts use:
//   TARGET [-max_total_time=S] [-runs=N] [-seed=K] [-max_len=B] FILE_OR_DIR...
// Every file is run once, then random mutations of them (bit flips, byte changes, inserts,
// erases, copies, interesting values) until the time or run budget ends. On a crash the input
// is written to ./crash-standalone (with sanitizers: from their death callback).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <unistd.h>
#include <fcntl.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define POLYCUBE_FUZZ_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POLYCUBE_FUZZ_SANITIZED 1
#endif
#endif
#ifdef POLYCUBE_FUZZ_SANITIZED
#include <sanitizer/common_interface_defs.h>
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);

namespace
{

std::vector<std::uint8_t> current; // the input being run, for the crash handlers

void SaveCurrent()
{
  const int fd = ::open("crash-standalone", O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0)
  {
    const ssize_t written = ::write(fd, current.data(), current.size());
    (void)written;
    ::close(fd);
  }
  const char note[] = "standalone fuzz driver: input written to ./crash-standalone\n";
  const ssize_t noted = ::write(2, note, sizeof(note) - 1);
  (void)noted;
}

void OnSignal(int signal)
{
  SaveCurrent();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void Mutate(std::vector<std::uint8_t>& data, std::mt19937_64& random, size_t maxLength,
  const std::vector<std::vector<std::uint8_t>>& corpus)
{
  const int count = 1 + static_cast<int>(random() % 4);
  for (int m = 0; m < count; ++m)
  {
    const size_t size = data.size();
    switch (random() % 7)
    {
      case 0:
        if (size)
        {
          data[random() % size] ^= static_cast<std::uint8_t>(1u << (random() % 8));
        }
        break;
      case 1:
        if (size)
        {
          data[random() % size] = static_cast<std::uint8_t>(random());
        }
        break;
      case 2:
        if (size < maxLength)
        {
          data.insert(data.begin() + static_cast<long>(random() % (size + 1)), static_cast<std::uint8_t>(random()));
        }
        break;
      case 3:
        if (size)
        {
          data.erase(data.begin() + static_cast<long>(random() % size));
        }
        break;
      case 4:
      {
        static const std::uint8_t interesting[] = { 0, 1, 2, 3, 5, 6, 7, 0x7f, 0x80, 0xfe, 0xff };
        if (size)
        {
          data[random() % size] = interesting[random() % sizeof(interesting)];
        }
        break;
      }
      case 5:
        if (size > 1)
        {
          // Copy a chunk within the input (repeats triangles or points).
          const size_t from = random() % size, length = 1 + random() % std::min<size_t>(size - from, 16);
          const size_t to = random() % size;
          std::vector<std::uint8_t> chunk(data.begin() + static_cast<long>(from),
            data.begin() + static_cast<long>(from + length));
          for (size_t i = 0; i < chunk.size() && to + i < size; ++i)
          {
            data[to + i] = chunk[i];
          }
        }
        break;
      default:
      {
        // Splice with another corpus input.
        const std::vector<std::uint8_t>& other = corpus[random() % corpus.size()];
        if (!other.empty() && size)
        {
          const size_t cut = random() % size;
          data.resize(cut);
          data.insert(data.end(), other.begin() + static_cast<long>(random() % other.size()), other.end());
        }
        break;
      }
    }
  }
  if (data.size() > maxLength)
  {
    data.resize(maxLength);
  }
}

} // namespace

int main(int argc, char** argv)
{
  double maxSeconds = 10;
  long long maxRuns = -1;
  unsigned long long seed = 1;
  size_t maxLength = 4096;
  std::vector<std::vector<std::uint8_t>> corpus;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&](const char* prefix) { return arg.substr(std::strlen(prefix)); };
    if (arg.rfind("-max_total_time=", 0) == 0)
    {
      maxSeconds = std::stod(value("-max_total_time="));
    }
    else if (arg.rfind("-runs=", 0) == 0)
    {
      maxRuns = std::stoll(value("-runs="));
    }
    else if (arg.rfind("-seed=", 0) == 0)
    {
      seed = std::stoull(value("-seed="));
    }
    else if (arg.rfind("-max_len=", 0) == 0)
    {
      maxLength = std::stoul(value("-max_len="));
    }
    else if (arg[0] == '-')
    {
      std::cerr << "standalone fuzz driver: ignoring option " << arg << "\n";
    }
    else
    {
      std::vector<std::string> files;
      if (std::filesystem::is_directory(arg))
      {
        for (const auto& entry : std::filesystem::directory_iterator(arg))
        {
          files.push_back(entry.path().string());
        }
        std::sort(files.begin(), files.end()); // directory order is not deterministic
      }
      else
      {
        files.push_back(arg);
      }
      for (const std::string& file : files)
      {
        std::ifstream in(file, std::ios::binary);
        corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
      }
    }
  }
  if (corpus.empty())
  {
    corpus.emplace_back();
  }
#ifdef POLYCUBE_FUZZ_SANITIZED
  __sanitizer_set_death_callback(&SaveCurrent);
#endif
  for (int s : { SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGILL })
  {
    std::signal(s, &OnSignal);
  }

  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  long long runs = 0;
  for (const auto& input : corpus)
  {
    current = input;
    LLVMFuzzerTestOneInput(current.data(), current.size());
    ++runs;
  }
  std::mt19937_64 random(seed);
  while ((maxRuns < 0 || runs < maxRuns) && elapsed() < maxSeconds)
  {
    current = corpus[random() % corpus.size()];
    Mutate(current, random, maxLength, corpus);
    LLVMFuzzerTestOneInput(current.data(), current.size());
    ++runs;
  }
  const double seconds = elapsed();
  std::cout << "standalone fuzz driver: " << runs << " runs in " << seconds << " s (" << runs / std::max(seconds, 1e-9)
            << " exec/s), " << corpus.size() << " seed inputs, seed " << seed << ", no crash\n";
  return 0;
}
