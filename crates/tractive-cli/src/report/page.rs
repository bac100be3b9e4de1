//! The page skeleton of a report: one self-contained HTML document (inline style, inline
//! script, nothing fetched), and the escaping of every piece of text that comes from a file.

/// The page's style: plain, readable on screen and on paper.
const STYLE: &str = "\
body{font-family:sans-serif;margin:1.5em auto;max-width:72em;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}
nav ul{list-style:none;padding:0;display:flex;flex-wrap:wrap;gap:.3em 1.2em}
table{border-collapse:collapse;margin:.5em 0 1.2em;font-size:.9em}
caption{text-align:left;font-weight:bold;padding:.3em 0}
th,td{border:1px solid #ccc;padding:.2em .5em;text-align:left;vertical-align:top}
th{background:#f0f0f0}
td.number{text-align:right;font-variant-numeric:tabular-nums}
tr.failed td{background:#fbe0e0;color:#8a0000;font-weight:bold}
.scroll{overflow-x:auto}
.tables{display:flex;flex-wrap:wrap;gap:0 2em;align-items:flex-start}
.problems{border-left:4px solid #c00;padding:.2em 1em;background:#fff3f3}
.warnings{border-left:4px solid #d80;padding:.2em 1em;background:#fff9ec}
figure{margin:1em 0 2em}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{margin-top:.3em}
pre{background:#f7f7f7;border:1px solid #ddd;padding:.7em;overflow-x:auto;font-size:.85em}
";

/// On load, counts the figures the browser shows (an image decoded, with a non-zero size on the
/// page) and writes `shown/total` into the body's `data-figures-visible`, for a reader's or a
/// test's check.
const SCRIPT: &str = "\
addEventListener('load',function(){
var images=document.querySelectorAll('figure img'),shown=0;
images.forEach(function(img){var box=img.getBoundingClientRect();
if(img.complete&&img.naturalWidth>0&&box.width>0&&box.height>0){shown++;}});
document.body.setAttribute('data-figures-visible',shown+'/'+images.length);});
";

/// `text` with `& < > " '` replaced by character references, safe in content and attributes.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// `text` (escaped) as a preformatted block.
pub fn preformatted(text: &str) -> String {
    format!("<pre>{}</pre>\n", escape(text))
}

/// A report page being put together: its title, a lead paragraph and its sections in order.
pub struct Page {
    title: String,
    lead: String,
    sections: Vec<(String, String, String)>,
}

impl Page {
    /// A page titled `title` with the paragraph `lead` under the title (both plain text).
    pub fn new(title: &str, lead: &str) -> Page {
        Page {
            title: title.to_string(),
            lead: lead.to_string(),
            sections: Vec::new(),
        }
    }

    /// Appends a section with anchor `id`, heading `heading` (plain text) and body `html`
    /// (markup, its text already escaped).
    pub fn section(&mut self, id: &str, heading: &str, html: String) {
        self.sections
            .push((id.to_string(), heading.to_string(), html));
    }

    /// The whole document: head with style and script, title, contents, sections.
    pub fn finish(self) -> String {
        let title = escape(&self.title);
        let mut html = format!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
             <title>{title}</title>\n<style>\n{STYLE}</style>\n<script>\n{SCRIPT}</script>\n\
             </head>\n<body data-figures-visible=\"not checked\">\n<header>\n<h1>{title}</h1>\n\
             <p>{}</p>\n</header>\n<nav><ul>\n",
            escape(&self.lead)
        );
        for (id, heading, _) in &self.sections {
            html.push_str(&format!(
                "<li><a href=\"#{}\">{}</a></li>\n",
                escape(id),
                escape(heading)
            ));
        }
        html.push_str("</ul></nav>\n<main>\n");
        for (id, heading, body) in &self.sections {
            html.push_str(&format!(
                "<section id=\"{}\">\n<h2>{}</h2>\n{body}</section>\n",
                escape(id),
                escape(heading)
            ));
        }
        html.push_str("</main>\n</body>\n</html>\n");
        html
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_characters_become_references_and_other_text_stays() {
        assert_eq!(
            escape(r#"<script>alert("x & 'y'")</script> Ω·m"#),
            "&lt;script&gt;alert(&quot;x &amp; &#39;y&#39;&quot;)&lt;/script&gt; Ω·m"
        );
        assert_eq!(escape(""), "");
    }

    #[test]
    fn the_page_escapes_its_title_lead_and_headings_and_lists_every_section() {
        let mut page = Page::new("EU07 <224 t>", "a & b");
        page.section("one", "First <h>", "<p>body</p>\n".into());
        page.section("two", "Second", preformatted("x < y"));
        let html = page.finish();
        assert!(html.contains("<title>EU07 &lt;224 t&gt;</title>"));
        assert!(html.contains("<h1>EU07 &lt;224 t&gt;</h1>"));
        assert!(html.contains("<p>a &amp; b</p>"));
        assert!(html.contains("<a href=\"#one\">First &lt;h&gt;</a>"));
        assert!(html.contains("<h2>Second</h2>\n<pre>x &lt; y</pre>"));
        assert!(!html.contains("<h>"));
        assert!(html.ends_with("</html>\n"));
    }
}
