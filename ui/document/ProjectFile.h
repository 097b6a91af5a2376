#pragma once
// The studio's side of `.oaproj` projects (core/project does the format): a document to a project
// and back.

#include "document/StudioDocument.h"

namespace origamic::ui {

/// Writes the document as a project, atomically. Throws std::runtime_error naming the file.
void saveDocument(StudioDocument& doc, const QString& path);
/// A project read but not yet given to a document.
struct ProjectContents {
    std::vector<ModelEntry> models;
    PipelineParams params;
    std::map<std::string, std::string> uiState;
};

/// Reads a project and parses every model it embeds. Throws InputError (file, element, what is wrong).
/// Touches no document, so it may run on a worker thread.
ProjectContents readProject(const QString& path);
/// Resets the document with a project read from `path`; clears the undo history.
void applyProject(StudioDocument& doc, ProjectContents contents, const QString& path);
/// readProject, then applyProject: the document is untouched when reading fails.
void loadDocument(StudioDocument& doc, const QString& path);

} // namespace origamic::ui
