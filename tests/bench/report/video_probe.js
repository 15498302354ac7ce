// Each video of the page, loaded with its first frame decoded: its source and
// duration, or its error, as JSON in a pre element once every video has answered.
const videos = Array.from(document.querySelectorAll('video'));
const results = new Array(videos.length);
let waiting = videos.length;
const out = document.createElement('pre');
out.id = 'probe';
document.body.appendChild(out);
function answer(i, r) {
  if (results[i]) return;
  results[i] = r;
  if (--waiting === 0) out.textContent = JSON.stringify(results);
}
videos.forEach((v, i) => {
  const src = v.getAttribute('src');
  v.addEventListener('loadeddata', () => answer(i, {src: src, duration: v.duration, width: v.videoWidth, height: v.videoHeight}));
  v.addEventListener('error', () => answer(i, {src: src, error: v.error ? v.error.code : -1}));
  v.preload = 'auto';
  v.load();
});
if (!videos.length) out.textContent = '[]';
