// Spline Lab host script: include it on a course page that embeds Spline Lab iframes and
// each iframe takes the height its content asks for (message "spline-lab:resize").
// Without it, an iframe simply keeps the height you gave it, and its curve fits inside that height.
(function () {
  window.addEventListener('message', function (event) {
    var data = event.data;
    if (!data || data.type !== 'spline-lab:resize' || typeof data.height !== 'number' || !isFinite(data.height)) return;
    var frames = document.getElementsByTagName('iframe');
    for (var i = 0; i < frames.length; i++) {
      if (frames[i].contentWindow === event.source) {
        frames[i].style.height = Math.min(Math.max(Math.round(data.height), 80), 20000) + 'px';
        // Told once: the frame now follows its content, so its plot may take its whole width.
        if (!frames[i].hasAttribute('data-spline-lab-sized')) {
          frames[i].setAttribute('data-spline-lab-sized', '');
          event.source.postMessage({ type: 'spline-lab:sized-by-host' }, '*');
        }
      }
    }
  });
})();
