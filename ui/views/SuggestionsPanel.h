#pragma once
// The Suggestions dock (issue 13): *Suggest* runs core/suggest on a worker thread with a progress bar
// and Cancel; cards appear as they are finished, each as a thumbnail of its layout with its score, and
// clicking one applies its light, k, turn, depth mode and κ to the document as one undo step.

#include "suggest/Suggest.h"
#include "views/CardPictures.h"

#include <QImage>
#include <QWidget>

#include <memory>
#include <thread>
#include <vector>

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;

namespace origamic::ui {

class StudioDocument;

class SuggestionsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SuggestionsPanel(StudioDocument* doc, QWidget* parent = nullptr);
    ~SuggestionsPanel() override;  ///< Stops and joins a running search.

    /// The search's size; the dock uses SuggestionSearch's defaults, tests a smaller one.
    void setSearch(int candidates, int fullResolution, int count);
    void startSearch();
    void cancelSearch();
    bool searching() const { return searching_; }
    int suggestionCount() const { return static_cast<int>(suggestions_.size()); }
    const Suggestion& suggestion(int row) const { return *suggestions_.at(static_cast<std::size_t>(row)); }
    /// Its picture in the list: the layout's thumbnail beside the card popped up at 90°.
    const QImage& picture(int row) const { return pictures_.at(static_cast<std::size_t>(row)); }
    static constexpr int kPictureHeight = 95;
    /// Applies suggestion `row` to the document: one undo step.
    void applySuggestion(int row);
    /// The document's card, shown above the suggestions with its score for comparison.
    void setCurrentCard(const CardResult& card);
    /// The same from its picture and score made beforehand (currentCardPictureOf, on any thread).
    void setCurrentCard(const CurrentCardPicture& picture);

signals:
    void searchFinished(bool cancelled);

private:
    void addFound(std::shared_ptr<const Suggestion> s, const QImage& picture);
    void appendItem(std::shared_ptr<const Suggestion> s, const QImage& picture);
    void showRanked(std::vector<std::shared_ptr<const Suggestion>> ranked, std::vector<QImage> pictures, bool cancelled);

    StudioDocument* doc_;
    QPushButton* suggest_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* status_;
    QLabel* currentPicture_;
    QLabel* currentText_;
    QListWidget* list_;
    SuggestionSearch search_;
    bool searching_ = false;
    std::vector<std::shared_ptr<const Suggestion>> suggestions_;
    std::vector<QImage> pictures_;  ///< One per suggestion, made on the worker thread.
    std::jthread worker_;  ///< Last member: joined first, while the widgets it posts to still exist.
};

} // namespace origamic::ui
