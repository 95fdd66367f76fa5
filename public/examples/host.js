// Example course-page script: points two iframes at Spline Lab's embed page (from the query
// parameter `embed`, or the copy next to this page) and logs what they say.
var base = new URLSearchParams(location.search).get('embed') || new URL('../embed.html', location.href).href;
document.getElementById('hermite').src = base + '#/hermite?views=curve,coefficients';
document.getElementById('bezier').src = base + '#/bezier?views=curve&theme=transparent';
window.splineLabEvents = [];
window.addEventListener('message', function (event) {
  var data = event.data;
  if (!data || typeof data.type !== 'string' || data.type.indexOf('spline-lab:') !== 0) return;
  window.splineLabEvents.push({ origin: event.origin, data: data });
  var item = document.createElement('li');
  item.textContent = data.type + (data.lesson ? ' (' + data.lesson + ')' : '');
  document.getElementById('log').appendChild(item);
});
/** Ask an embed for its state; resolves with its reply. */
window.askState = function (frameId, id) {
  return new Promise(function (resolve) {
    function listen(event) {
      if (event.data && event.data.type === 'spline-lab:state' && event.data.id === id) {
        window.removeEventListener('message', listen);
        resolve(event.data);
      }
    }
    window.addEventListener('message', listen);
    document.getElementById(frameId).contentWindow.postMessage({ type: 'spline-lab:get-state', id: id }, '*');
  });
};
