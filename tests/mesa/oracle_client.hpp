// Runs glshim_mesa_oracle from a test and reads what it reports (spec notes §10: Mesa as a second opinion).
#pragma once

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "oracle_protocol.hpp"

extern char** environ;

namespace glshim::test::mesa {

#ifndef GLSHIM_MESA_ORACLE
#error "GLSHIM_MESA_ORACLE must name the glshim_mesa_oracle executable"
#endif

inline const char* oraclePath() { return GLSHIM_MESA_ORACLE; }

// Starts the oracle with these arguments; returns the pid, or -1.
inline pid_t spawnOracle(const std::vector<std::string>& args) {
    std::vector<std::string> all{oraclePath()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, oraclePath(), nullptr, nullptr, argv.data(), environ) != 0) return -1;
    return pid;
}

// Waits for a spawned oracle; returns its exit status (or -1 if it did not exit normally).
inline int waitOracle(pid_t pid) {
    if (pid < 0) return -1;
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs several oracle invocations at once (one per core is what the suite can afford) and
// returns their exit statuses.
inline std::vector<int> runOraclesInParallel(const std::vector<std::vector<std::string>>& jobs) {
    std::vector<pid_t> pids;
    for (const auto& args : jobs) pids.push_back(spawnOracle(args));
    std::vector<int> statuses;
    for (pid_t pid : pids) statuses.push_back(waitOracle(pid));
    return statuses;
}

// Runs the jobs with at most `width` processes at a time (in order: job k starts once job
// k - width has ended); the statuses in the jobs' order.
inline std::vector<int> runOracles(const std::vector<std::vector<std::string>>& jobs, std::size_t width) {
    std::vector<pid_t> pids(jobs.size(), -1);
    std::vector<int> statuses(jobs.size(), -1);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
        if (k >= width) statuses[k - width] = waitOracle(pids[k - width]);
        pids[k] = spawnOracle(jobs[k]);
    }
    for (std::size_t k = jobs.size() > width ? jobs.size() - width : 0; k < jobs.size(); ++k)
        statuses[k] = waitOracle(pids[k]);
    return statuses;
}

// A directory of its own under $TMPDIR (or /tmp) for the results files, removed at destruction.
class ScratchDir {
public:
    ScratchDir() {
        const char* base = std::getenv("TMPDIR");
        std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") +
                              "/glshim_mesa_XXXXXX";
        std::vector<char> buf(pattern.begin(), pattern.end());
        buf.push_back('\0');
        if (mkdtemp(buf.data()) != nullptr) path_ = buf.data();
    }
    ~ScratchDir() {
        for (const std::string& f : files_) std::remove(f.c_str());
        if (!path_.empty()) rmdir(path_.c_str());
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    bool ok() const { return !path_.empty(); }
    std::string file(const std::string& name) {
        files_.push_back(path_ + "/" + name);
        return files_.back();
    }

private:
    std::string path_;
    std::vector<std::string> files_;
};

struct SceneResult {
    std::uint32_t seed = 0;
    std::vector<float> values;  // vertexCount * kFloatsPerVertex
    int vertexCount() const { return static_cast<int>(values.size()) / kFloatsPerVertex; }
};

struct Results {
    ResultsHeader header{};
    std::vector<SceneResult> scenes;
};

// Reads a results file; an empty `scenes` with `error` set on failure.
inline Results readResults(const std::string& path, std::string& error) {
    Results r;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) {
        error = "cannot open " + path;
        return r;
    }
    if (std::fread(&r.header, sizeof r.header, 1, f) != 1 ||
        std::memcmp(r.header.magic, kResultsMagic, sizeof r.header.magic) != 0) {
        error = "bad header in " + path;
        std::fclose(f);
        return r;
    }
    for (std::uint32_t k = 0; k < r.header.sceneCount; ++k) {
        SceneRecordHeader rh{};
        if (std::fread(&rh, sizeof rh, 1, f) != 1) {
            error = "truncated " + path;
            break;
        }
        SceneResult s;
        s.seed = rh.seed;
        s.values.resize(static_cast<std::size_t>(rh.vertexCount) * kFloatsPerVertex);
        if (std::fread(s.values.data(), sizeof(float), s.values.size(), f) != s.values.size()) {
            error = "truncated " + path;
            break;
        }
        r.scenes.push_back(std::move(s));
    }
    std::fclose(f);
    return r;
}

// Runs one deviation probe and parses its "key value..." lines.
inline std::map<std::string, std::vector<double>> runProbe(const std::string& name) {
    std::map<std::string, std::vector<double>> out;
    const std::string cmd = std::string("'") + oraclePath() + "' --deviation " + name;
    std::FILE* p = popen(cmd.c_str(), "r");
    if (p == nullptr) return out;
    char line[1024];
    while (std::fgets(line, sizeof line, p) != nullptr) {
        std::istringstream in(line);
        std::string key;
        in >> key;
        std::vector<double> values;
        double v = 0.0;
        while (in >> v) values.push_back(v);
        if (!key.empty()) out[key] = values;
    }
    if (pclose(p) != 0) out.clear();
    return out;
}

// The probe names the oracle knows.
inline std::vector<std::string> listProbes() {
    std::vector<std::string> names;
    const std::string cmd = std::string("'") + oraclePath() + "' --list-deviations";
    std::FILE* p = popen(cmd.c_str(), "r");
    if (p == nullptr) return names;
    char line[256];
    while (std::fgets(line, sizeof line, p) != nullptr) {
        std::string s(line);
        while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
        if (!s.empty()) names.push_back(s);
    }
    pclose(p);
    return names;
}

}  // namespace glshim::test::mesa
