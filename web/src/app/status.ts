// <html data-state="busy|idle">: busy while any visible view is still computing.

export class Status {
  private busy = new Set<string>();

  set(view: string, busy: boolean): void {
    if (busy) this.busy.add(view);
    else this.busy.delete(view);
    document.documentElement.dataset.state = this.busy.size > 0 ? 'busy' : 'idle';
    document.documentElement.dataset.busy = [...this.busy].join(' ');
  }
}
