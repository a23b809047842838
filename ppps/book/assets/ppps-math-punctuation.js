/* A formula in the text and the punctuation after it stay on one line: a line never starts with the
   full stop, comma, semicolon, colon or closing bracket that follows inline math.  Browsers may break
   between a typeset formula (an inline block) and the text after it; once MathJax has typeset the page,
   each such formula and its punctuation are wrapped in one span that does not break. */
(function () {
  "use strict";
  var PUNCTUATION = /^[.,;:!?)\]\u2019\u201d]+/;

  function keepTogether() {
    document.querySelectorAll("mjx-container:not([display='true'])").forEach(function (typeset) {
      var math = typeset.parentElement && typeset.parentElement.matches("span.math") ? typeset.parentElement : typeset;
      var next = math.nextSibling;
      if (!next || next.nodeType !== Node.TEXT_NODE) return;
      var found = PUNCTUATION.exec(next.data);
      if (!found) return;
      var span = document.createElement("span");
      span.className = "ppps-math-punctuation";
      math.parentNode.insertBefore(span, math);
      span.appendChild(math);
      span.appendChild(document.createTextNode(found[0]));
      next.data = next.data.slice(found[0].length);
    });
  }

  function whenTypeset() {
    if (window.MathJax && window.MathJax.startup && window.MathJax.startup.promise) {
      window.MathJax.startup.promise.then(keepTogether);
    }
  }

  if (document.readyState === "complete") whenTypeset(); else window.addEventListener("load", whenTypeset);
})();
