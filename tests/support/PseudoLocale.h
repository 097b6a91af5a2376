#pragma once
// The pseudo locale for tests: a translation that wraps every line of every source string of the .ts in
// ⟦…⟧ (scripts/pseudo_translation.py, built to origamic_pseudo.qm). With it installed, any visible text
// without the markers escaped translation — a string not passed through tr(), or one not in the .ts yet.
// unmarkedTexts() walks a widget tree and lists such texts with where they were found.

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QComboBox>
#include <QCoreApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QRegularExpression>
#include <QSet>
#include <QSpinBox>
#include <QStringList>
#include <QTabBar>
#include <QTextDocumentFragment>
#include <QTranslator>
#include <QWidget>

#include <memory>

namespace origamic::test {

inline const QChar kPseudoOpen(0x27e6), kPseudoClose(0x27e7);

/// The compiled pseudo translation; ORIGAMIC_PSEUDO_QM overrides the build tree's file.
inline QString pseudoTranslationFile()
{
    const QString env = qEnvironmentVariable("ORIGAMIC_PSEUDO_QM");
    return env.isEmpty() ? QStringLiteral(ORIGAMIC_PSEUDO_QM) : env;
}

/// Installs the pseudo translation for its lifetime (create it before the widgets, or retranslate them).
class PseudoLocale {
public:
    PseudoLocale() : translator_(std::make_unique<QTranslator>())
    {
        loaded_ = translator_->load(pseudoTranslationFile()) && QCoreApplication::installTranslator(translator_.get());
    }
    ~PseudoLocale()
    {
        if (loaded_) QCoreApplication::removeTranslator(translator_.get());
    }
    PseudoLocale(const PseudoLocale&) = delete;
    PseudoLocale& operator=(const PseudoLocale&) = delete;
    bool loaded() const { return loaded_; }

private:
    std::unique_ptr<QTranslator> translator_;
    bool loaded_ = false;
};

/// True when a line needs no translation or carries its markers: once the ⟦…⟧ spans are cut out, only
/// numbers, punctuation and unit symbols (mm, px, ms, °, %, x of "150x200") may remain.
inline bool lineIsMarked(const QString& line)
{
    QString rest;
    int depth = 0;
    for (const QChar c : line) {
        if (c == kPseudoOpen) ++depth;
        else if (c == kPseudoClose && depth > 0) --depth;
        else if (depth == 0) rest += c;
    }
    static const QRegularExpression word(QStringLiteral("\\p{L}+"));
    static const QSet<QString> units = {QStringLiteral("mm"), QStringLiteral("px"), QStringLiteral("ms"),
                                        QStringLiteral("x"), QStringLiteral("deg")};
    for (auto it = word.globalMatch(rest); it.hasNext();)
        if (!units.contains(it.next().captured())) return false;
    return true;
}

/// Every line of `text` is marked (or `text` is user data named in `allowed`).
inline bool isMarked(const QString& text, const QStringList& allowed = {})
{
    if (allowed.contains(text)) return true;
    for (const QString& line : text.split(QLatin1Char('\n')))
        if (!lineIsMarked(line)) return false;
    return true;
}

/// The lines of a program's output that are not marked, for command-line tools.
inline QStringList unmarkedLines(const QString& output, const QStringList& allowed = {})
{
    QStringList bad;
    for (const QString& line : output.split(QLatin1Char('\n')))
        if (!allowed.contains(line) && !lineIsMarked(line)) bad << line;
    return bad;
}

namespace detail {

inline QString describe(const QObject* o)
{
    QString d = QString::fromLatin1(o->metaObject()->className());
    if (!o->objectName().isEmpty()) d += QLatin1Char('#') + o->objectName();
    return d;
}

struct TextWalk {
    const QStringList& allowed;
    QStringList bad;
    QSet<const QAction*> seenActions;

    void check(const QString& where, const QString& what, const QString& text)
    {
        if (!text.trimmed().isEmpty() && !isMarked(text, allowed))
            bad << QStringLiteral("%1 %2: \"%3\"").arg(where, what, text);
    }

    void action(const QString& where, const QAction* a)
    {
        if (a->isSeparator() || seenActions.contains(a)) return;
        seenActions.insert(a);
        const QString at = where + QStringLiteral(" > action ") + describe(a);
        check(at, QStringLiteral("text"), a->text());
        check(at, QStringLiteral("toolTip"), a->toolTip());
        check(at, QStringLiteral("statusTip"), a->statusTip());
    }

    void widget(QWidget* w)
    {
        const QString at = describe(w);
        if (w->isWindow() || qobject_cast<QDockWidget*>(w)) check(at, QStringLiteral("windowTitle"), w->windowTitle());
        check(at, QStringLiteral("toolTip"), w->toolTip());
        check(at, QStringLiteral("statusTip"), w->statusTip());
        check(at, QStringLiteral("whatsThis"), w->whatsThis());
        if (auto* l = qobject_cast<QLabel*>(w)) {
            const QString t =
                Qt::mightBeRichText(l->text()) ? QTextDocumentFragment::fromHtml(l->text()).toPlainText() : l->text();
            check(at, QStringLiteral("text"), t);
        }
        if (auto* b = qobject_cast<QAbstractButton*>(w)) check(at, QStringLiteral("text"), b->text());
        if (auto* g = qobject_cast<QGroupBox*>(w)) check(at, QStringLiteral("title"), g->title());
        if (auto* m = qobject_cast<QMenu*>(w)) check(at, QStringLiteral("title"), m->title());
        if (auto* t = qobject_cast<QTabBar*>(w))
            for (int i = 0; i < t->count(); ++i) {
                check(at, QStringLiteral("tab %1").arg(i), t->tabText(i));
                check(at, QStringLiteral("tab %1 toolTip").arg(i), t->tabToolTip(i));
            }
        if (auto* e = qobject_cast<QLineEdit*>(w)) check(at, QStringLiteral("placeholderText"), e->placeholderText());
        if (auto* s = qobject_cast<QAbstractSpinBox*>(w))
            check(at, QStringLiteral("specialValueText"), s->specialValueText());
        if (auto* s = qobject_cast<QSpinBox*>(w)) {
            check(at, QStringLiteral("prefix"), s->prefix());
            check(at, QStringLiteral("suffix"), s->suffix());
        }
        if (auto* s = qobject_cast<QDoubleSpinBox*>(w)) {
            check(at, QStringLiteral("prefix"), s->prefix());
            check(at, QStringLiteral("suffix"), s->suffix());
        }
        if (auto* c = qobject_cast<QComboBox*>(w))
            for (int i = 0; i < c->count(); ++i) check(at, QStringLiteral("item %1").arg(i), c->itemText(i));
        if (auto* v = qobject_cast<QAbstractItemView*>(w); v && v->model())
            for (int i = 0; i < v->model()->columnCount(); ++i)
                check(at, QStringLiteral("header %1").arg(i), v->model()->headerData(i, Qt::Horizontal).toString());
        if (auto* g = qobject_cast<QGraphicsView*>(w); g && g->scene())
            for (const QGraphicsItem* item : g->scene()->items()) {
                check(at, QStringLiteral("scene item toolTip"), item->toolTip());
                if (auto* s = dynamic_cast<const QGraphicsSimpleTextItem*>(item))
                    check(at, QStringLiteral("scene text"), s->text());
                if (auto* s = dynamic_cast<const QGraphicsTextItem*>(item))
                    check(at, QStringLiteral("scene text"), s->toPlainText());
            }
        for (const QAction* a : w->actions()) action(at, a);
    }
};

} // namespace detail

/// Every text of `root` and its children (titles, labels, buttons, actions, menus, tabs, tooltips, scene
/// tooltips...) that lacks the pseudo markers, as "Class#name property: "text"". `allowed` lists texts
/// that are user data (file names, model names) and need no translation.
inline QStringList unmarkedTexts(QWidget* root, const QStringList& allowed = {})
{
    detail::TextWalk walk{allowed, {}, {}};
    walk.widget(root);
    for (QWidget* w : root->findChildren<QWidget*>()) walk.widget(w);
    return walk.bad;
}

} // namespace origamic::test
