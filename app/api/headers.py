"""The security headers every response carries, and the Content-Security-Policies of the pages."""

from __future__ import annotations

#: The page and everything else: scripts, styles, pictures and API calls from this origin only, no inline code
#: (static/app.js sets styles through the CSSOM, which a CSP allows; it injects SVG without style attributes).
CSP = ("default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
       "font-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'")

#: Swagger UI (/docs): its page starts the bundle with one inline script, allowed by its hash (added per
#: response), and swagger-ui.css draws its icons from data: URLs.
DOCS_CSP = ("default-src 'self'; script-src 'self' {hashes}; style-src 'self'; img-src 'self' data:; "
            "connect-src 'self'; font-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; "
            "frame-ancestors 'none'")

SECURITY_HEADERS = {
    "X-Content-Type-Options": "nosniff",  # a download is never run as a script or page it was not served as
    "X-Frame-Options": "DENY",  # for browsers without CSP frame-ancestors: no clickjacking
    "Referrer-Policy": "no-referrer",  # scene ids in URLs stay private
}
