// The page's entry point: hand over to the app, which owns routing and layout.
const app = document.getElementById('app')!;
app.textContent = 'Kinelab is starting…';
