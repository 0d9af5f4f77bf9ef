// Recording mode: a timeline to scrub, play and pause, like a video player over the inspection. The gateway
// owns the clock (PROTOCOL.md `timeline`); the slider follows it except while a finger is on it.

function formatOffset(ns) {
  const s = Math.max(0, ns / 1e9);
  const m = Math.floor(s / 60);
  return `${m}:${(s - m * 60).toFixed(1).padStart(4, '0')}`;
}

export class Timeline {
  constructor({ element, play, scrub, position, rate, send }) {
    this.element = element;
    this.play = play;
    this.scrub = scrub;
    this.position = position;
    this.rate = rate;
    this.send = send;
    this.state = null;
    this.dragging = false;
    scrub.addEventListener('pointerdown', () => (this.dragging = true));
    scrub.addEventListener('input', () => this.showPosition(this.sliderNs()));
    scrub.addEventListener('change', () => {
      this.dragging = false;
      this.send({ type: 'seek', position_ns: this.sliderNs() });
    });
    play.addEventListener('click', () => {
      if (this.state?.playing) this.send({ type: 'pause' });
      else this.send({ type: 'play', rate: Number(rate.value) });
    });
    rate.addEventListener('change', () => {
      if (this.state?.playing) this.send({ type: 'play', rate: Number(rate.value) });
    });
  }

  sliderNs() {
    const { start_ns: start, end_ns: end } = this.state;
    return Math.round(start + (Number(this.scrub.value) / Number(this.scrub.max)) * (end - start));
  }

  update(timeline) {
    this.state = timeline;
    this.element.hidden = false;
    this.play.textContent = timeline.playing ? '❚❚' : '▶';
    if (!this.dragging) {
      const span = Math.max(timeline.end_ns - timeline.start_ns, 1);
      this.scrub.value = String(Math.round(((timeline.position_ns - timeline.start_ns) / span) * Number(this.scrub.max)));
      this.showPosition(timeline.position_ns);
    }
  }

  showPosition(ns) {
    const { start_ns: start, end_ns: end } = this.state;
    this.position.textContent = `${formatOffset(ns - start)} / ${formatOffset(end - start)}`;
  }
}
