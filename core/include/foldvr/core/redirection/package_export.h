#pragma once
// `foldvr export`: a project's fresh bake and folding as a redirection package (runtime/include/foldvr/runtime/package.h,
// docs/formats.md "Package") for the runtime library.
#include <string>

#include "foldvr/runtime/package.h"

namespace foldvr {

class Context;
struct Project;

// Everything the package holds, from the project's derived results. Throws InputError when the bake or the
// folding is missing or stale (naming the command that brings it up to date), or when an input is unreadable.
Package buildPackage(const Project& project, Context& context);
// The manifest (JSON): format and version, units and axes, the physical space, every parameter group of the
// project, the fingerprints of the inputs, and what the sections hold.
std::string packageManifest(const Project& project, const Package& package);
// buildPackage, then writes the file atomically (a previous package at `path` stays whole until the new one is
// complete). Returns the number of bytes written.
struct ExportOptions {
    std::string path;  // the package file, written atomically
};
size_t exportPackage(const Project& project, const ExportOptions& options, Context& context);

}  // namespace foldvr
