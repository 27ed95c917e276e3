#pragma once
// Derived results (feature map, folding, walkthroughs, reports) live in "<project file>.d/". Each stage writes a
// stamp with the fingerprint of everything it was computed from; a result whose stamp differs from the current
// fingerprint is stale. Fingerprints chain: the fold's includes the bake's, so a new scene makes both stale.
#include <string>

namespace foldvr {

struct Project;

enum class Stage { Bake, Fold, Walk, Evaluate };
const char* stageName(Stage stage);

enum class ResultStatus { Missing, Fresh, Stale };
const char* toString(ResultStatus status);

// 64-bit FNV-1a of the stage's inputs as 16 hex digits: the scene file and the files it references, the navigation
// mesh, the physical space, and the parameter groups the stage reads. Throws InputError if an input is unreadable.
std::string inputFingerprint(const Project& project, Stage stage);

// Of what the bake's kept terms depend on (feature_terms.h): the scene and the layer settings, i.e. the bake's
// parameters other than the weights w1-w6 and the blur (applied when f is combined) and the viewpoint spacing and
// eye height (the terms record their viewpoints themselves).
std::string layerFingerprint(const Project& project);

// Hash of a file's bytes, and of a glTF's referenced buffers and images too.
std::string fileFingerprint(const std::string& path);
std::string sceneFingerprint(const std::string& gltfPath);

class DerivedResults {
public:
    explicit DerivedResults(const Project& project);
    const std::string& folder() const { return folder_; }
    std::string pathOf(const std::string& fileName) const;  // a file inside the folder
    void ensureFolder() const;                              // creates the folder when missing
    ResultStatus status(Stage stage) const;
    // Writes the stamp for the current inputs (atomically); call after the stage's files are in place.
    void markFresh(Stage stage) const;
    std::string storedFingerprint(Stage stage) const;  // empty when there is no stamp

private:
    const Project& project_;
    std::string folder_;
};

}  // namespace foldvr
