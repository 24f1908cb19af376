#pragma once
// Text placed in SVG and HTML, by one set of rules: the five characters markup
// gives meaning to become entities, so text is safe between tags and inside a
// quoted attribute.

#include <string>
#include <string_view>

namespace nefbm {

// For SVG (XML 1.0, which allows no C0 control but tab and line breaks): the
// text made valid UTF-8 (utf8_text.h), every C0 control as a space (tab and
// line breaks too: plot text is one line), & < > " ' as &amp; &lt; &gt; &quot; &apos;.
std::string xml_escape(std::string_view text);

// For HTML: & < > " ' as &amp; &lt; &gt; &quot; &#39;; other bytes unchanged.
std::string html_escape(std::string_view text);

// A relative path as a URL: every byte but unreserved characters (A-Z a-z 0-9
// - _ . ~) and '/' percent-encoded, so a name with a space, '#' or '?' still
// links to its file. Also safe in a quoted attribute.
std::string url_path(std::string_view path);

}  // namespace nefbm
