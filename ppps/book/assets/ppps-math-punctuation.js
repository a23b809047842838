/* A formula in the text and the punctuation around it stay on one line: a line never starts with the
   full stop, comma, semicolon, colon or closing bracket that follows inline math, nor ends with the
   opening bracket before it.  Browsers may break between a typeset formula (an inline block) and the
   text beside it; once MathJax has typeset the page, each such formula and its punctuation are wrapped
   in one span that does not break. */
(function () {
  "use strict";
  var PUNCTUATION = /^[.,;:!?)\]\u2019\u201d]+/;
  var OPENING = /[(\[\u2018\u201c]+$/;

  function keepTogether() {
    document.querySelectorAll("mjx-container:not([display='true'])").forEach(function (typeset) {
      var math = typeset.parentElement && typeset.parentElement.matches("span.math") ? typeset.parentElement : typeset;
      var next = math.nextSibling, before = math.previousSibling;
      var after = next && next.nodeType === Node.TEXT_NODE ? PUNCTUATION.exec(next.data) : null;
      var opening = before && before.nodeType === Node.TEXT_NODE ? OPENING.exec(before.data) : null;
      if (!after && !opening) return;
      var span = document.createElement("span");
      span.className = "ppps-math-punctuation";
      math.parentNode.insertBefore(span, math);
      if (opening) {
        before.data = before.data.slice(0, before.data.length - opening[0].length);
        span.appendChild(document.createTextNode(opening[0]));
      }
      span.appendChild(math);
      if (after) {
        span.appendChild(document.createTextNode(after[0]));
        next.data = next.data.slice(after[0].length);
      }
    });
  }

  function whenTypeset() {
    if (window.MathJax && window.MathJax.startup && window.MathJax.startup.promise) {
      window.MathJax.startup.promise.then(keepTogether);
    }
  }

  if (document.readyState === "complete") whenTypeset(); else window.addEventListener("load", whenTypeset);
})();
